// ns per rotation of every method at N = 2090 (the paper's Table 3: the
// pendulum set), 10^4 and 10^6. `--export-dir DIR` also writes the data sets
// as quat-wxyz CSV so tools/bench-vs-scipy.py times SciPy on the same data.
#include <benchmark/benchmark.h>

#include <cstring>
#include <fstream>
#include <iomanip>
#include <map>

#include "rotavg/core/generators.hpp"
#include "rotavg/core/methods.hpp"

namespace {

using rotavg::RotationSet;

// N = 2090 is the pendulum simulation itself; larger N are clustered sets
// with the pendulum's spread (case 2 with sigma 0.2).
const RotationSet& data(std::size_t n) {
  static std::map<std::size_t, RotationSet> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  RotationSet set;
  if (n == 2090) {
    set = rotavg::generate_pendulum();
    set.rotations.resize(std::min(set.size(), n));
    set.labels.clear();
  } else {
    set = rotavg::generate_case2(static_cast<int>(n), 0.2, rotavg::case2_default_mean(), 42);
  }
  return cache.emplace(n, std::move(set)).first->second;
}

void run_method(benchmark::State& state, const std::string& id) {
  const RotationSet& set = data(static_cast<std::size_t>(state.range(0)));
  rotavg::SolverOptions options;
  options.residuals = false;  // the algorithm proper, as the paper's Table 3
  for (auto _ : state) {
    const rotavg::MethodResult r = rotavg::average(id, set, options);
    benchmark::DoNotOptimize(r.rotation);
    if (r.status != rotavg::Status::ok) state.SkipWithError(("status: " + r.message).c_str());
  }
  state.counters["ns_per_rotation"] = benchmark::Counter(
      static_cast<double>(set.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["N"] = static_cast<double>(set.size());
}

// Issue 11's global check: 10^6 samples of case 2 (sigma 0.2, every sample
// within 90 deg: certified at once), then with a fraction of them replaced by
// rotations uniform over SO(3) (0.1%: a handful beyond 90 deg; 50%: outliers).
const RotationSet& with_far_samples(int per_mille) {
  static std::map<int, RotationSet> cache;
  auto it = cache.find(per_mille);
  if (it != cache.end()) return it->second;
  RotationSet set = data(1000000);
  rotavg::NormalSampler normal(7);
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (normal.uniform() * 1000 >= per_mille) continue;
    const double w = normal(), x = normal(), y = normal(), z = normal();
    set.rotations[i] = rotavg::Quat(w, x, y, z).normalized();  // uniform on S^3
  }
  return cache.emplace(per_mille, std::move(set)).first->second;
}

void global_check(benchmark::State& state, const std::string& id) {
  const RotationSet& set = with_far_samples(static_cast<int>(state.range(0)));
  rotavg::SolverOptions options;
  options.residuals = false;
  for (auto _ : state) {
    const rotavg::MethodResult r = rotavg::average(id, set, options);
    benchmark::DoNotOptimize(r.rotation);
    if (r.status != rotavg::Status::ok) state.SkipWithError(("status: " + r.message).c_str());
  }
  state.counters["far_per_mille"] = static_cast<double>(state.range(0));
  const rotavg::MethodResult r = rotavg::average(id, set, options);
  state.counters["iterations"] = r.iterations;
  state.SetLabel(r.warnings.empty() ? r.message : r.warnings.front());
}

// The catalog's methods one after another; `seven`: the first seven only
// (the paper's and ri-l1, without ri-trim's consensus search and hinge-axis).
void methods_together(benchmark::State& state, bool seven) {
  const RotationSet& set = data(static_cast<std::size_t>(state.range(0)));
  rotavg::SolverOptions options;
  options.residuals = false;
  std::vector<std::string> ids;
  for (const rotavg::MethodInfo& m : rotavg::method_catalog()) {
    if (!seven || ids.size() < 7) ids.push_back(m.id);
  }
  for (auto _ : state) {
    for (const std::string& id : ids) {
      benchmark::DoNotOptimize(rotavg::average(id, set, options).rotation);
    }
  }
  std::string label;
  for (const std::string& id : ids) label += (label.empty() ? "" : " ") + id;
  state.SetLabel(label);
}

void export_sets(const char* dir) {
  for (std::size_t n : {std::size_t{2090}, std::size_t{10000}, std::size_t{1000000}}) {
    const RotationSet& set = data(n);
    std::ofstream out(std::string(dir) + "/bench_" + std::to_string(set.size()) + ".csv");
    out << "qw,qx,qy,qz\n" << std::setprecision(17);
    for (const rotavg::Quat& q : set.rotations) {
      out << q.w() << ',' << q.x() << ',' << q.y() << ',' << q.z() << '\n';
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--export-dir") == 0) {
      export_sets(argv[i + 1]);
      return 0;
    }
  }
  for (const rotavg::MethodInfo& m : rotavg::method_catalog()) {
    benchmark::RegisterBenchmark(("method/" + m.id).c_str(), run_method, m.id)
        ->Arg(2090)
        ->Arg(10000)
        ->Arg(1000000)
        ->Unit(benchmark::kMicrosecond);
  }
  for (const char* id : {"ri-m", "ri-rv", "ri-l1"}) {
    benchmark::RegisterBenchmark((std::string("global_check/") + id).c_str(), global_check, id)
        ->Arg(0)
        ->Arg(1)
        ->Arg(500)
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::RegisterBenchmark("all_methods_together", methods_together, false)
      ->Arg(2090)
      ->Unit(benchmark::kMicrosecond);
  benchmark::RegisterBenchmark("seven_methods_together", methods_together, true)
      ->Arg(2090)
      ->Unit(benchmark::kMicrosecond);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
