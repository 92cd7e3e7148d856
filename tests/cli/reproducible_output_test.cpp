// The same input gives the same output, run after run, whatever the thread
// count and the kernel build (issue 14), also for pathological input: weights
// whose sum overflows, denormal and zero weights, antipodal quaternions,
// rotations by pi, a 1e-9 rad cloud large enough for the parallel sums.
// Only the timings may differ.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "run_rotavg.hpp"

namespace rotavg::cli_test {
namespace {

// `average --json` of `path` with `env`, its timings removed.
std::string results(const std::string& path, const std::vector<std::string>& env) {
  const RunResult r = run_program(ROTAVG_EXE, {"average", "--json", path}, env);
  EXPECT_EQ(r.exit_code, 0) << path << "\n" << r.err;
  nlohmann::json j = nlohmann::json::parse(r.out, nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << r.out;
  if (j.is_discarded() || !j.contains("methods")) return r.out;
  for (nlohmann::json& m : j["methods"]) m.erase("time_ms");
  return j.dump();
}

std::string row(double w, double x, double y, double z, double weight) {
  std::ostringstream s;
  s.precision(17);
  s << w << ',' << x << ',' << y << ',' << z << ',' << weight << '\n';
  return s.str();
}

std::vector<std::pair<std::string, std::string>> pathological_files() {
  const std::string header = "qw,qx,qy,qz,weight\n";
  std::mt19937_64 rng(1414);
  std::normal_distribution<double> g;
  std::string overflow = header, tiny = header, antipodal = header, at_pi = header, cloud = header;
  for (int i = 0; i < 2000; ++i) {
    const double a = 0.3 * g(rng), b = 0.3 * g(rng), c = 0.3 * g(rng);
    const double n = std::sqrt(1 + a * a + b * b + c * c);
    overflow += row(1 / n, a / n, b / n, c / n, 1.7e308 * (0.5 + 0.5 * (i % 3) / 2.0));
    tiny += row(1 / n, a / n, b / n, c / n, i % 4 == 0 ? 0.0 : 5e-324 * (1 + i % 7));
    const double s = i % 2 ? 1.0 : -1.0;  // q and -q: the same rotation
    antipodal += row(s / n, s * a / n, s * b / n, s * c / n, 1.0);
    // Rotations by pi about scattered axes, and by nearly pi.
    const double m = std::sqrt(a * a + b * b + c * c);
    at_pi += row(i % 3 ? 0.0 : 1e-13, a / m, b / m, c / m, 1.0 + i % 5);
  }
  for (int i = 0; i < 100000; ++i) {
    const double a = 1e-9 * g(rng), b = 1e-9 * g(rng), c = 1e-9 * g(rng);
    cloud += row(0.5, 0.5 + a, 0.5 + b, 0.5 + c, 1.0 + (i % 10) * 0.1);
  }
  return {{"overflowing-weights.csv", overflow},
          {"denormal-weights.csv", tiny},
          {"antipodal.csv", antipodal},
          {"rotations-by-pi.csv", at_pi},
          {"tight-cloud-100k.csv", cloud}};
}

TEST(ReproducibleOutput, SameResultsRunAfterRunForAnyThreadCountAndKernelBuild) {
  TempDir dir;
  for (const auto& [name, text] : pathological_files()) {
    const std::string path = dir.write(name, text);
    const std::string first = results(path, {"OMP_NUM_THREADS=1"});
    EXPECT_NE(first.find("\"methods\""), std::string::npos) << name;
    EXPECT_EQ(results(path, {"OMP_NUM_THREADS=1"}), first) << name << ": a second run differs";
    for (const char* threads : {"OMP_NUM_THREADS=2", "OMP_NUM_THREADS=3", "OMP_NUM_THREADS=8"})
      EXPECT_EQ(results(path, {threads}), first) << name << ", " << threads;
    EXPECT_EQ(results(path, {"OMP_NUM_THREADS=2", "ROTAVG_KERNELS=baseline"}), first)
        << name << ", baseline kernels";
  }
}

}  // namespace
}  // namespace rotavg::cli_test
