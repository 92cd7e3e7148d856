// Rigid fits of marker captures (issue 13's goal: 10^6 frames of 5 markers in
// under 0.5 s on 2 cores), and reading a C3D file (goal: >= 300 MB/s).
#include <benchmark/benchmark.h>

#include "rotavg/core/generators.hpp"
#include "rotavg/core/io/read_markers.hpp"
#include "rotavg/core/io/write_markers.hpp"
#include "rotavg/core/markers.hpp"

namespace {

const rotavg::MarkerTrajectories& capture() {
  static const rotavg::MarkerTrajectories m = [] {
    rotavg::PendulumMarkerOptions o;
    o.pendulum.frames = 1000000;
    o.pendulum.rate_hz = 500.0;
    return rotavg::generate_pendulum_markers(o);
  }();
  return m;
}

void BM_FitFirstFrame(benchmark::State& state) {
  const rotavg::MarkerTrajectories& m = capture();
  rotavg::MarkerFitOptions o;
  o.reference = rotavg::ReferenceShape::first;
  for (auto _ : state) benchmark::DoNotOptimize(rotavg::fit_markers(m, o));
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(m.frames));
}
BENCHMARK(BM_FitFirstFrame)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_FitMeanShape(benchmark::State& state) {
  const rotavg::MarkerTrajectories& m = capture();
  int rounds = 0;
  for (auto _ : state) {
    const rotavg::MarkerFit fit = rotavg::fit_markers(m);
    rounds = fit.iterations;
    benchmark::DoNotOptimize(fit.set.rotations.data());
  }
  state.counters["procrustes_rounds"] = rounds;
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(m.frames));
}
BENCHMARK(BM_FitMeanShape)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ParseC3d(benchmark::State& state) {
  static const std::string bytes = rotavg::io::c3d_bytes(capture());
  for (auto _ : state) benchmark::DoNotOptimize(rotavg::io::parse_c3d(bytes, "bench.c3d"));
  state.SetBytesProcessed(state.iterations() * static_cast<std::int64_t>(bytes.size()));
}
BENCHMARK(BM_ParseC3d)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
