// The C++ side of tools/bench-python.py: an (N, 4) float64 array of
// quaternions (w, x, y, z) in memory, built into a set by the reader of
// arrays (io::read_memory_rotations) and averaged by analyse(), as
// rotavg.average does from Python, timed in process.
//   bench_memory_average RAW_FILE N METHODS REPEATS
// prints the best seconds of the whole, then of the read alone.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include "rotavg/core/io/read_memory.hpp"
#include "rotavg/core/request/analyse.hpp"

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: %s RAW_FILE N METHODS REPEATS\n", argv[0]);
    return 2;
  }
  const std::size_t n = std::stoul(argv[2]);
  std::vector<double> values(n * 4);
  std::ifstream in(argv[1], std::ios::binary);
  in.read(reinterpret_cast<char*>(values.data()), std::streamsize(values.size() * sizeof(double)));
  if (!in) {
    std::fprintf(stderr, "%s: cannot read %zu float64 values\n", argv[1], values.size());
    return 2;
  }
  rotavg::io::MemoryArray array;
  array.data = values.data();
  array.shape = {n, 4};
  rotavg::io::ReadOptions read;
  read.format = "quat-wxyz";
  rotavg::request::AnalysisRequest request;
  request.methods.methods = argv[3];
  double best = 1e300, best_read = 1e300;
  for (int r = 0; r < std::stoi(argv[4]); ++r) {
    const auto start = std::chrono::steady_clock::now();
    rotavg::io::ReadResult input = rotavg::io::read_memory_rotations(array, "rotations", read);
    const std::chrono::duration<double> read_took = std::chrono::steady_clock::now() - start;
    const rotavg::request::Analysis a = rotavg::request::analyse(request, std::move(input));
    const std::chrono::duration<double> took = std::chrono::steady_clock::now() - start;
    if (a.results.empty()) return 1;
    best = std::min(best, took.count());
    best_read = std::min(best_read, read_took.count());
  }
  std::printf("%.9g %.9g\n", best, best_read);
  return 0;
}
