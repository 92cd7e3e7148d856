// The desktop app with 10^6 samples, as a user meets it (issue 10 goals, on
// this machine): from File > Open to the drawn cloud under 1.5 s (the points
// are drawn while the averages are computed); turning the
// view at 10 frames per second or more (a drag draws the cloud thinned, the
// whole cloud when it stops). The real window, real mouse events:
//   xvfb-run -a -s "-screen 0 1920x1200x24" build/tests/bench_gui/bench_gui_view
#include <benchmark/benchmark.h>

#include <QAction>
#include <QApplication>
#include <QElapsedTimer>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>
#include <chrono>
#include <cmath>
#include <memory>

#include "gui_test_util.hpp"
#include "rotavg/core/generators.hpp"
#include "rotavg/core/io/write_rotations.hpp"
#include "rotavg/widgets/active_subset.hpp"
#include "rotavg/widgets/subset_model.hpp"
#include "rotavg/widgets/vtk_view.hpp"

namespace {

using rotavg::test::make_window;
using rotavg::test::open_and_wait;

// The paper's test case 2 with 10^6 samples, written once per run.
const QString& million_file() {
  static const QString path = [] {
    const QString p = rotavg::test::temp_path("million.csv");
    rotavg::Case2Options o;
    o.count = 1000000;
    rotavg::io::write_rotations_file(p.toStdString(), rotavg::generate_case2(o), "quat-wxyz", "");
    return p;
  }();
  return path;
}

// The same with every 100th sample 2 rad about x: 10^4 outliers the window flags.
const QString& million_outliers_file() {
  static const QString path = [] {
    const QString p = rotavg::test::temp_path("million-outliers.csv");
    rotavg::Case2Options o;
    o.count = 1000000;
    rotavg::RotationSet set = rotavg::generate_case2(o);
    const rotavg::Quat far(std::cos(1.0), std::sin(1.0), 0, 0);
    for (std::size_t i = 0; i < set.size(); i += 100) set.rotations[i] = far;
    rotavg::io::write_rotations_file(p.toStdString(), set, "quat-wxyz", "");
    return p;
  }();
  return path;
}

// Samples > Exclude Flagged Outliers on the 10^6 set (10^4 flagged): until the
// subset's averages, tables and colours are shown (ActiveSubset::shown; the
// view is recoloured in the same step), then until that frame is drawn.
void BM_ExcludeFlagged(benchmark::State& state) {
  const QString path = million_outliers_file();
  for (auto _ : state) {
    state.PauseTiming();
    auto w = make_window();
    if (!open_and_wait(*w, path)) state.SkipWithError("the file did not load");
    auto* subset = w->findChild<rotavg::widgets::ActiveSubset*>("active_subset");
    QSignalSpy shown(subset, &rotavg::widgets::ActiveSubset::shown);
    QSignalSpy frame(rotavg::test::view(*w), &rotavg::widgets::VtkView::frame_rendered);
    QTest::qWait(300);
    frame.clear();
    state.ResumeTiming();
    QElapsedTimer clock;
    clock.start();
    w->findChild<QAction*>("exclude_flagged")->trigger();
    if (!shown.wait(60000)) state.SkipWithError("no new averages");
    const double to_shown = clock.nsecsElapsed() * 1e-9;
    frame.clear();
    if (!frame.wait(20000)) state.SkipWithError("no frame drawn");
    state.SetIterationTime(clock.nsecsElapsed() * 1e-9);
    state.counters["shown_s"] = to_shown;
    state.counters["kept"] = double(subset->model()->count());
  }
}

// File > Open of the 10^6-row file until it is drawn with its averages.
void BM_OpenToDrawnCloud(benchmark::State& state) {
  const QString path = million_file();
  for (auto _ : state) {
    auto w = make_window();
    QTest::qWait(200);
    QElapsedTimer clock;
    clock.start();
    if (!open_and_wait(*w, path)) state.SkipWithError("the file did not load");
    state.SetIterationTime(clock.nsecsElapsed() * 1e-9);
  }
}

// File > Open of the 10^6-row file until its points are drawn (the averages
// follow: LoadJob::points_ready).
void BM_OpenToDrawnPoints(benchmark::State& state) {
  const QString path = million_file();
  for (auto _ : state) {
    auto w = make_window();
    QTest::qWait(200);
    QSignalSpy points(rotavg::test::load_job(*w), &rotavg::widgets::LoadJob::points_ready);
    QSignalSpy frame(rotavg::test::view(*w), &rotavg::widgets::VtkView::frame_rendered);
    QElapsedTimer clock;
    clock.start();
    w->open_file(path);
    if (!points.wait(60000)) state.SkipWithError("no points_ready");
    frame.clear();
    if (!frame.wait(20000)) state.SkipWithError("no frame drawn");
    state.SetIterationTime(clock.nsecsElapsed() * 1e-9);
    if (!open_and_wait(*w, path)) state.SkipWithError("the file did not load");
  }
}

// One frame per mouse move of a drag over the 10^6 cloud (or, for the cost
// of everything but the points, over the 100 of case2.csv).
void drag_frames(benchmark::State& state, const QString& path) {
  auto w = make_window();
  if (!open_and_wait(*w, path)) state.SkipWithError("the file did not load");
  rotavg::widgets::SceneView* v = rotavg::test::view(*w);
  const QPoint c = v->rect().center();
  QTest::mousePress(v, Qt::LeftButton, {}, c);
  QSignalSpy frame(v, &rotavg::widgets::VtkView::frame_rendered);
  int k = 0;
  for (auto _ : state) {
    QElapsedTimer clock;
    clock.start();
    QTest::mouseMove(v, c + QPoint(3 * (k % 40) - 60, k % 7));
    ++k;
    if (!frame.wait(5000)) state.SkipWithError("no frame drawn");
    state.SetIterationTime(clock.nsecsElapsed() * 1e-9);
  }
  QTest::mouseRelease(v, Qt::LeftButton, {}, c);
  state.counters["fps"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_DragFrame(benchmark::State& state) { drag_frames(state, million_file()); }
void BM_DragFrame100(benchmark::State& state) {
  drag_frames(state, rotavg::test::data_file("case2.csv"));
}

// A still frame of the whole 10^6 cloud (what the drag avoids).
void BM_StillFrame(benchmark::State& state) {
  auto w = make_window();
  if (!open_and_wait(*w, million_file())) state.SkipWithError("the file did not load");
  rotavg::widgets::SceneView* v = rotavg::test::view(*w);
  QSignalSpy frame(v, &rotavg::widgets::VtkView::frame_rendered);
  for (auto _ : state) {
    QElapsedTimer clock;
    clock.start();
    v->request_render();
    if (!frame.wait(5000)) state.SkipWithError("no frame drawn");
    state.SetIterationTime(clock.nsecsElapsed() * 1e-9);
  }
  state.counters["fps"] =
      benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_OpenToDrawnCloud)->UseManualTime()->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OpenToDrawnPoints)->UseManualTime()->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DragFrame)->UseManualTime()->Iterations(60)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DragFrame100)->UseManualTime()->Iterations(60)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ExcludeFlagged)->UseManualTime()->Iterations(3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StillFrame)->UseManualTime()->Iterations(10)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  if (qEnvironmentVariableIsEmpty("QT_XCB_GL_INTEGRATION"))
    qputenv("QT_XCB_GL_INTEGRATION", "xcb_glx");
  QSurfaceFormat::setDefaultFormat(rotavg::widgets::VtkView::default_format());
  QStandardPaths::setTestModeEnabled(true);  // the user's settings stay untouched
  QApplication app(argc, argv);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
