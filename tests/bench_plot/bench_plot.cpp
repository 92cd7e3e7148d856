// The plot's speed goal (issue 12): a time plot of 10^6 samples redraws in
// under 100 ms, a redraw being the envelope recomputed and one frame rendered
// off screen (OSMesa), as the GUI's panel does when the series changes; a
// marker move (the slider, Play) is a frame without the envelope.
#include <benchmark/benchmark.h>

#include "offscreen_window.hpp"
#include "plot_cases.hpp"
#include "plot_chart.hpp"
#include "plot_envelope.hpp"
#include "rotavg/render/live_plot.hpp"
#include "rotavg/render/osmesa.hpp"

namespace {

using namespace rotavg::render;

void redraw(benchmark::State& state, int width, int height) {
  install_osmesa_backend();
  const PlotSeries series = testing::large_series(std::size_t(state.range(0)), true);
  detail::OffscreenWindow window(width, height, Backend::osmesa);
  detail::PlotChart chart;
  chart.set_series(series, width, height);
  chart.attach(window.window());
  window.window()->Render();  // the first frame compiles shaders and lays out text
  for (auto _ : state) {
    chart.set_series(series, width, height);
    window.window()->Render();
    window.window()->WaitForCompletion();
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_RedrawTimePlot800x500(benchmark::State& state) { redraw(state, 800, 500); }
void BM_RedrawTimePlot1600x1000(benchmark::State& state) { redraw(state, 1600, 1000); }
BENCHMARK(BM_RedrawTimePlot800x500)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RedrawTimePlot1600x1000)
    ->Arg(4000)
    ->Arg(1000000)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The plot panel's slider and Play (issue 12): the marker moves and one
// frame is drawn, the envelope of 10^6 samples not recomputed (LivePlot).
void BM_MoveMarker1600x300(benchmark::State& state) {
  install_osmesa_backend();
  const PlotSeries series = testing::large_series(std::size_t(state.range(0)), false);
  detail::OffscreenWindow window(1600, 300, Backend::osmesa);
  LivePlot plot;
  plot.set_series(series, 1600, 300, 0.9);
  plot.attach(window.window());
  window.window()->Render();
  std::size_t i = 0;
  for (auto _ : state) {
    plot.set_marker(i = (i + 9973) % series.x.size());
    window.window()->Render();
    window.window()->WaitForCompletion();
  }
  if (plot.layouts() != 1) state.SkipWithError("the marker recomputed the plotted data");
}
BENCHMARK(BM_MoveMarker1600x300)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();

// The envelope alone (two classes, 10^6 samples, 1400 columns).
void BM_Envelope(benchmark::State& state) {
  const PlotSeries s = testing::large_series(std::size_t(state.range(0)), true);
  for (auto _ : state)
    benchmark::DoNotOptimize(detail::column_envelopes(s.x, s.y, s.selected, 0, 100, 1400));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_Envelope)->Arg(1000000)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
