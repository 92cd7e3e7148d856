// Confidence regions (issue 11): 1000 bootstrap replicates of all methods on the
// pendulum (test case 4, 2093 samples) under 1 s on 2 cores (all_methods), each
// method's share, and the asymptotic regions for comparison. Main-thread CPU and real time both
// reported (UseRealTime).
#include <benchmark/benchmark.h>

#include "rotavg/core/confidence.hpp"
#include "rotavg/core/generators.hpp"
#include "rotavg/core/methods.hpp"

namespace {

const rotavg::RotationSet& pendulum() {
  static const rotavg::RotationSet set = rotavg::generate_pendulum();
  return set;
}

void region(benchmark::State& state, const std::string& id, rotavg::ConfidenceKind kind) {
  const rotavg::RotationSet& set = pendulum();
  const rotavg::MethodResult mean = rotavg::average(id, set);
  rotavg::ConfidenceOptions options;
  options.kind = kind;
  options.replicates = 1000;
  for (auto _ : state) {
    const rotavg::ConfidenceOutcome r = rotavg::confidence_region(id, set, mean.rotation, options);
    if (!r.region) state.SkipWithError(("no region: " + r.reason).c_str());
    benchmark::DoNotOptimize(r.region);
  }
  state.counters["samples"] = static_cast<double>(set.size());
}

// Every method's bootstrap region in turn: the goal is this total.
void all_methods(benchmark::State& state) {
  const rotavg::RotationSet& set = pendulum();
  rotavg::ConfidenceOptions options;
  options.kind = rotavg::ConfidenceKind::bootstrap;
  options.replicates = 1000;
  std::vector<rotavg::MethodResult> means;
  for (const rotavg::MethodInfo& m : rotavg::method_catalog())
    if (!m.axis_only) means.push_back(rotavg::average(m.id, set));
  for (auto _ : state)
    for (const rotavg::MethodResult& mean : means) {
      const rotavg::ConfidenceOutcome r =
          rotavg::confidence_region(mean.id, set, mean.rotation, options);
      if (!r.region) state.SkipWithError(("no region: " + r.reason).c_str());
    }
}

}  // namespace

int main(int argc, char** argv) {
  for (const rotavg::MethodInfo& m : rotavg::method_catalog()) {
    if (m.axis_only) continue;
    benchmark::RegisterBenchmark(("bootstrap_1000/" + m.id).c_str(), region, m.id,
                                 rotavg::ConfidenceKind::bootstrap)
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime();
    benchmark::RegisterBenchmark(("asymptotic/" + m.id).c_str(), region, m.id,
                                 rotavg::ConfidenceKind::asymptotic)
        ->Unit(benchmark::kMicrosecond)
        ->UseRealTime();
  }
  benchmark::RegisterBenchmark("bootstrap_1000/all_methods", all_methods)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
