// Time to load large data set files, and the memory it takes. The goal
// (issue 2): 10^6 quaternions, 82 MB of CSV, in under 0.3 s on 2 cores with
// peak memory near the data's own 32 MB.
#include <benchmark/benchmark.h>
#include <sys/resource.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "rotavg/core/io/read_rotations.hpp"
#include "test_support/temp_dir.hpp"

namespace {

double peak_rss_mb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // Linux reports KiB
}

// A temporary directory with the generated files, removed at exit.
struct Files {
  rotavg::test_support::TempDir dir{"bench-io"};
  std::string quat = write(dir.path("quat.csv"), 1000000, false);
  std::string matrix = write(dir.path("matrix.csv"), 200000, true);

  // Random unit quaternions (or their matrices), 17 significant digits.
  static std::string write(const std::string& path, int rows, bool as_matrix) {
    std::FILE* f = std::fopen(path.c_str(), "w");
    std::mt19937_64 rng(42);
    std::normal_distribution<double> g;
    std::fputs(as_matrix ? "r11,r12,r13,r21,r22,r23,r31,r32,r33\n" : "qw,qx,qy,qz\n", f);
    for (int i = 0; i < rows; ++i) {
      Eigen::Quaterniond q(g(rng), g(rng), g(rng), g(rng));
      q.normalize();
      if (as_matrix) {
        const Eigen::Matrix3d m = q.toRotationMatrix();
        for (int k = 0; k < 9; ++k) std::fprintf(f, k ? ",%.17g" : "%.17g", m(k / 3, k % 3));
        std::fputc('\n', f);
      } else {
        std::fprintf(f, "%.17g,%.17g,%.17g,%.17g\n", q.w(), q.x(), q.y(), q.z());
      }
    }
    std::fclose(f);
    return path;
  }
};

Files& files() {
  static Files f;
  return f;
}

void report(benchmark::State& state, std::size_t rows, const std::string& path) {
  state.counters["rows"] = static_cast<double>(rows);
  state.counters["file_MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
  state.counters["rows_per_s"] =
      benchmark::Counter(static_cast<double>(rows), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["peak_rss_MB"] = peak_rss_mb();
}

void BM_ReadQuatCsvFile(benchmark::State& state) {
  const std::string& path = files().quat;
  static const double before = peak_rss_mb();  // the process before its first read
  state.counters["rss_before_MB"] = before;
  std::size_t rows = 0;
  for (auto _ : state) {
    const rotavg::io::ReadResult r = rotavg::io::read_rotations(path);
    rows = r.set.size();
    benchmark::DoNotOptimize(r.set.rotations.data());
  }
  report(state, rows, path);
}

void BM_ReadMatrixCsvFile(benchmark::State& state) {
  const std::string& path = files().matrix;
  std::size_t rows = 0;
  for (auto _ : state) {
    const rotavg::io::ReadResult r = rotavg::io::read_rotations(path);
    rows = r.set.size();
    benchmark::DoNotOptimize(r.set.rotations.data());
  }
  report(state, rows, path);
}

// The same quaternion file already in memory (the GUI's paste, tests).
void BM_ParseQuatCsvMemory(benchmark::State& state) {
  const std::string& path = files().quat;
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  std::size_t rows = 0;
  for (auto _ : state) {
    const rotavg::io::ReadResult r = rotavg::io::parse_rotations(text, path);
    rows = r.set.size();
    benchmark::DoNotOptimize(r.set.rotations.data());
  }
  report(state, rows, path);
}

}  // namespace

// The file benchmark first, so its peak memory is not that of the others.
BENCHMARK(BM_ReadQuatCsvFile)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ReadMatrixCsvFile)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ParseQuatCsvMemory)->Unit(benchmark::kMillisecond)->UseRealTime();

BENCHMARK_MAIN();
