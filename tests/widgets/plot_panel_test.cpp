// The plot dock driven in the real window (issue 12): it shows the loaded
// set (Fig. 3, right: the angle about the reference axis against time); a
// click in 3-D moves its marker; a click in it selects the nearest sample
// everywhere; a drag brushes a time range with the bounds dragged over;
// Escape clears the band; the slider moves only the marker; Play advances
// the current sample, Pause stops it, and playing stops at the last one.
#include "rotavg/widgets/plot_panel.hpp"

#include <gtest/gtest.h>
#include <vtkChartXY.h>

#include <QComboBox>
#include <QDockWidget>
#include <QItemSelectionModel>
#include <QLabel>
#include <QMenu>
#include <QMenuBar>
#include <QSignalSpy>
#include <QSlider>
#include <QStatusBar>
#include <QTableView>
#include <QTest>
#include <QToolButton>
#include <cmath>

#include "gui_test_util.hpp"
#include "rotavg/core/angles.hpp"
#include "rotavg/core/rotation.hpp"
#include "rotavg/widgets/dock_layout.hpp"
#include "rotavg/widgets/playback.hpp"
#include "rotavg/widgets/plot_view.hpp"

namespace rotavg::test {
namespace {

const render::Rgb kMarker{217 / 255.0, 0, 217 / 255.0};

widgets::PlotPanel* plot_panel(widgets::MainWindow& w) {
  return w.findChild<widgets::PlotPanel*>();
}

// The plot dock in front (a tab beside Data) and drawn.
widgets::PlotView* shown_plot(widgets::MainWindow& w) {
  w.findChild<widgets::DockLayout*>()->plot()->raise();
  widgets::PlotView* v = plot_panel(w)->view();
  v->request_render();
  QTest::qWait(100);
  return v;
}

QImage frame_of(widgets::PlotView* v) {
  QSignalSpy drawn(v, &widgets::VtkView::frame_rendered);
  v->request_render();
  drawn.wait(5000);
  return v->grabFramebuffer();
}

QPoint logical(QPointF p) { return QPoint(int(std::lround(p.x())), int(std::lround(p.y()))); }

std::optional<std::size_t> selected(widgets::MainWindow& w) { return view(w)->selected(); }

TEST(PlotPanel, ShowsTheLoadedSetAsTheAngleAboutTheReferenceAxisAgainstTime) {
  auto w = make_window();
  widgets::PlotView* v = shown_plot(*w);
  ASSERT_FALSE(v->plot().has_series());
  const int empty = count_non_background(frame_of(v));
  ASSERT_TRUE(open_and_wait(*w, data_file("pendulum-full.csv")));
  ASSERT_TRUE(v->plot().has_series());
  const auto data = dataset(*w);
  const RotationSet& set = data->input.set;
  const render::PlotSeries& s = v->plot().series();
  ASSERT_EQ(s.x.size(), set.size());
  EXPECT_EQ(s.x_label, "time (s)");
  EXPECT_FALSE(s.x_whole);
  // The twist about the ri-rv average's axis, from the formula here.
  const AxisAngle ref = axis_angle_from_quat(data->result("ri-rv")->rotation);
  for (std::size_t i : {std::size_t(0), std::size_t(1234), set.size() - 1}) {
    EXPECT_DOUBLE_EQ(s.x[i], set.time(i));
    EXPECT_NEAR(s.y[i], twist_angle(set.rotations[i], ref.axis) * kDegPerRad, 1e-9) << i;
  }
  // The pendulum swings both ways by about 35 degrees.
  EXPECT_LT(*std::min_element(s.y.begin(), s.y.end()), -20);
  EXPECT_GT(*std::max_element(s.y.begin(), s.y.end()), 20);
  // 4000 samples on fewer pixel columns: the envelope, one plot, and the
  // marker and band plots (hidden).
  EXPECT_GE(v->plot().chart()->GetNumberOfPlots(), 1);
  const int loaded = count_non_background(frame_of(v));
  EXPECT_GT(loaded, empty + 1000) << empty << " " << loaded;
  screenshot("gui-plot-panel.png");
  // A narrow window: the plot is a tab under a view of the window's width,
  // and the window is not widened by it.
  w->resize(800, 600);
  w->reset_layout();
  QTest::qWait(200);
  EXPECT_EQ(w->width(), 800);
  shown_plot(*w);
  EXPECT_GT(count_non_background(frame_of(v)), empty + 1000);
  screenshot("gui-plot-panel-800x600.png");
  w->resize(1400, 900);
  w->reset_layout();
  QTest::qWait(200);
  // y: the rotation angle (never negative) and the distance to ri-rv.
  plot_panel(*w)->y_choice()->setCurrentIndex(widgets::PlotPanel::Angle);
  EXPECT_GE(*std::min_element(v->plot().series().y.begin(), v->plot().series().y.end()), 0);
  plot_panel(*w)->y_choice()->setCurrentIndex(widgets::PlotPanel::Residual);
  EXPECT_NEAR(v->plot().series().y[7],
              geodesic_distance(data->result("ri-rv")->rotation, set.rotations[7]) * kDegPerRad,
              1e-9);
  // x: the index.
  plot_panel(*w)->x_choice()->setCurrentIndex(1);
  EXPECT_TRUE(v->plot().series().x_whole);
  EXPECT_EQ(v->plot().series().x[7], 7);
}

TEST(PlotPanel, FollowsTheReferenceMethod) {
  auto w = make_window();
  ASSERT_TRUE(open_and_wait(*w, data_file("pendulum-full.csv")));
  widgets::PlotView* v = shown_plot(*w);
  const double before = v->plot().series().y[100];
  methods_panel(*w)->set_current("eu-svd");
  const auto data = dataset(*w);
  const AxisAngle ref = axis_angle_from_quat(data->result("eu-svd")->rotation);
  EXPECT_NEAR(v->plot().series().y[100],
              twist_angle(data->input.set.rotations[100], ref.axis) * kDegPerRad, 1e-9);
  EXPECT_TRUE(plot_panel(*w)->y_choice()->currentText().contains("eu-svd"));
  EXPECT_NEAR(v->plot().series().y[100], before, 1.0);  // nearly the same axis
}

TEST(PlotPanel, AClickIn3DMovesTheMarkerAndAClickInThePlotSelectsTheNearestSample) {
  auto w = make_window();
  // Test case 3: three samples far apart; no times, so x is the index.
  ASSERT_TRUE(open_and_wait(*w, data_file("case3.csv")));
  widgets::PlotView* v = shown_plot(*w);
  EXPECT_TRUE(v->plot().series().x_whole);
  EXPECT_FALSE(v->plot().marker());
  EXPECT_EQ(count_color(frame_of(v), kMarker, 30), 0);
  widgets::SceneView* scene = view(*w);
  const auto d = scene->display_position(2);
  ASSERT_TRUE(d);
  const double dpr = scene->devicePixelRatioF();
  const int dev_h = int(std::lround(scene->height() * dpr));
  QTest::mouseClick(
      scene, Qt::LeftButton, {},
      QPoint(int(std::lround(d->x() / dpr)), int(std::lround((dev_h - 1 - d->y()) / dpr))));
  ASSERT_EQ(selected(*w), 2u);
  EXPECT_EQ(v->plot().marker(), 2u);
  EXPECT_GT(count_color(frame_of(v), kMarker, 30), 20);
  // A table row moves it too.
  sample_table(*w)->selectRow(1);
  EXPECT_EQ(v->plot().marker(), 1u);
  // A click in the plot, a few pixels off sample 0's point, selects it in
  // the view and the table.
  const auto p = v->sample_position(0);
  ASSERT_TRUE(p);
  QTest::mouseClick(v, Qt::LeftButton, {}, logical(*p + QPointF(3, -2)));
  EXPECT_EQ(selected(*w), 0u);
  EXPECT_EQ(sample_table(*w)->currentIndex().row(), 0);
  EXPECT_EQ(v->plot().marker(), 0u);
  // Escape in the 3-D view clears the marker with the selection.
  scene->setFocus();
  QTest::keyClick(scene, Qt::Key_Escape);
  EXPECT_FALSE(v->plot().marker());
}

TEST(PlotPanel, ADragBrushesThatTimeRangeAndEscapeClearsIt) {
  auto w = make_window();
  ASSERT_TRUE(open_and_wait(*w, data_file("pendulum-full.csv")));
  widgets::PlotView* v = shown_plot(*w);
  widgets::PlotPanel* panel = plot_panel(*w);
  QSignalSpy brushed(panel, &widgets::PlotPanel::range_brushed);
  QSignalSpy cleared(panel, &widgets::PlotPanel::brush_cleared);
  const int y = v->height() / 2;
  const QPoint from(int(std::lround(v->position_of_x(1.0))), y);
  const QPoint to(int(std::lround(v->position_of_x(3.0))), y);
  QTest::mousePress(v, Qt::LeftButton, {}, from);
  QTest::mouseMove(v, QPoint((from.x() + to.x()) / 2, y));
  QTest::mouseMove(v, to);
  QTest::mouseRelease(v, Qt::LeftButton, {}, to);
  ASSERT_EQ(brushed.count(), 1);
  const double x0 = brushed[0][0].toDouble(), x1 = brushed[0][1].toDouble();
  // Within a pixel (of the 8 s axis) of the points dragged from and to.
  const double pixel = (v->plot().data_x(1) - v->plot().data_x(0)) * v->devicePixelRatioF();
  EXPECT_NEAR(x0, 1.0, 1.5 * pixel);
  EXPECT_NEAR(x1, 3.0, 1.5 * pixel);
  ASSERT_TRUE(v->brush());
  EXPECT_DOUBLE_EQ(v->brush()->first, x0);
  // The brushed samples are the highlighted rows, and the status says which.
  const auto& set = dataset(*w)->input.set;
  int inside = 0;
  for (std::size_t i = 0; i < set.size(); ++i) inside += set.time(i) >= x0 && set.time(i) <= x1;
  EXPECT_GT(inside, 900);  // 500 Hz for 2 s
  EXPECT_EQ(sample_table(*w)->selectionModel()->selectedRows().size(), inside);
  QString status;
  for (QLabel* l : w->statusBar()->findChildren<QLabel*>()) status += l->text() + "\n";
  EXPECT_TRUE(status.contains("brushed")) << status.toStdString();
  EXPECT_TRUE(status.contains("samples")) << status.toStdString();
  // The band is drawn (a frame that differs from the unbrushed one).
  v->setFocus();
  const QImage with_band = frame_of(v);
  QTest::keyClick(v, Qt::Key_Escape);
  EXPECT_EQ(cleared.count(), 1);
  EXPECT_FALSE(v->brush());
  EXPECT_FALSE(v->plot().brush());
  EXPECT_NE(with_band, frame_of(v));
  EXPECT_LE(sample_table(*w)->selectionModel()->selectedRows().size(), 1);
}

TEST(PlotPanel, TheSliderMovesOnlyTheMarker) {
  auto w = make_window();
  ASSERT_TRUE(open_and_wait(*w, data_file("pendulum-full.csv")));
  widgets::PlotView* v = shown_plot(*w);
  QSlider* slider = plot_panel(*w)->slider();
  EXPECT_EQ(slider->maximum(), int(dataset(*w)->input.set.size()) - 1);
  const std::size_t layouts = v->plot().layouts();
  for (int k = 1; k < 40; ++k) {
    slider->setValue(k * 97);
    ASSERT_EQ(selected(*w), std::size_t(k * 97)) << k;  // times are in order: rank = index
    EXPECT_EQ(v->plot().marker(), std::size_t(k * 97));
  }
  EXPECT_EQ(v->plot().layouts(), layouts);  // no envelope recomputed
  // And a selection elsewhere moves the slider.
  w->select_sample(2500);
  EXPECT_EQ(slider->value(), 2500);
}

TEST(PlotPanel, PlayAdvancesTheCurrentSamplePauseStopsItAndTheEndStopsIt) {
  auto w = make_window();
  ASSERT_TRUE(open_and_wait(*w, data_file("pendulum-full.csv")));
  shown_plot(*w);
  widgets::PlotPanel* panel = plot_panel(*w);
  widgets::Playback* playback = panel->playback();
  w->select_sample(0);
  QTest::mouseClick(panel->play_button(), Qt::LeftButton);
  ASSERT_TRUE(playback->playing());
  // At 500 Hz the current sample moves on within a few frames.
  EXPECT_TRUE(QTest::qWaitFor([&] { return selected(*w).value_or(0) > 10; }, 20000));
  QTest::mouseClick(panel->play_button(), Qt::LeftButton);
  EXPECT_FALSE(playback->playing());
  const auto paused_at = selected(*w);
  QTest::qWait(3 * widgets::Playback::kFrameMs);
  EXPECT_EQ(selected(*w), paused_at);
  EXPECT_EQ(panel->view()->plot().marker(), paused_at);
  // Near the end, fast: it stops at the last sample.
  const std::size_t last = dataset(*w)->input.set.size() - 1;
  w->select_sample(last - 20);
  playback->set_speed(10);
  QTest::mouseClick(panel->play_button(), Qt::LeftButton);
  EXPECT_TRUE(QTest::qWaitFor([&] { return !playback->playing(); }, 20000));
  EXPECT_EQ(selected(*w), last);
  // Play again starts over.
  QTest::mouseClick(panel->play_button(), Qt::LeftButton);
  EXPECT_TRUE(playback->playing());
  EXPECT_LT(selected(*w).value_or(last), last);
  QTest::mouseClick(panel->play_button(), Qt::LeftButton);
}

TEST(PlotPanel, IsAViewMenuDockThatCanBeHidden) {
  auto w = make_window();
  QDockWidget* dock = w->findChild<widgets::DockLayout*>()->plot();
  EXPECT_TRUE(dock->isVisible());
  dock->toggleViewAction()->trigger();
  EXPECT_FALSE(dock->isVisible());
  bool in_menu = false;
  for (QAction* m : w->menuBar()->actions())
    if (m->menu()) in_menu |= m->menu()->actions().contains(dock->toggleViewAction());
  EXPECT_TRUE(in_menu);
}

}  // namespace
}  // namespace rotavg::test
