// Issue 12's goal: excluding samples from a 10^5-sample set and recomputing
// every method on the new subset, as the window's SubsetJob does it
// (widgets::average_subset: select_samples, then every averaging method),
// under 150 ms. No window: the work the job runs off the GUI thread.
#include <benchmark/benchmark.h>

#include <algorithm>

#include "rotavg/core/generators.hpp"
#include "rotavg/core/methods.hpp"
#include "rotavg/core/request/analyse.hpp"
#include "rotavg/widgets/loader.hpp"
#include "rotavg/widgets/subset_job.hpp"

namespace {

using namespace rotavg;

std::shared_ptr<const widgets::Dataset> dataset(std::size_t n) {
  auto data = std::make_shared<widgets::Dataset>();
  data->input.set = generate_case2(int(n), 0.2, case2_default_mean(), 42);
  request::AnalysisRequest req;  // every method, as the window's LoadJob asks
  req.methods.methods.clear();
  for (const MethodInfo& m : method_catalog())
    req.methods.methods += (req.methods.methods.empty() ? "" : ",") + m.id;
  data->results = request::analyse_set(req, data->input.set).results;
  return data;
}

// Each iteration a new subset: a different tenth of the samples left out.
void BM_RecomputeAllMethodsForANewSubset(benchmark::State& state) {
  const std::size_t n = std::size_t(state.range(0));
  static const auto data = dataset(n);
  widgets::SubsetRequest request{data, std::vector<bool>(n, true), std::nullopt};
  std::size_t round = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::fill(request.included.begin(), request.included.end(), true);
    for (std::size_t i = round++ % 10; i < n; i += 10) request.included[i] = false;
    state.ResumeTiming();
    const widgets::SubsetOutcome outcome = widgets::average_subset(request);
    benchmark::DoNotOptimize(outcome.results.data());
  }
  state.counters["N"] = double(n);
  state.counters["goal_ms"] = 150;
}
BENCHMARK(BM_RecomputeAllMethodsForANewSubset)->Arg(100000)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
