// The Plot panel shows what is averaged (issue 27): after Keep Positive it
// greys the other half, as `rotavg plot --positive` does; a brush narrows the
// subset to the samples in its range (Shift adds them); Undo takes the band
// away with the subset it made.
#include <gtest/gtest.h>

#include <QAction>
#include <QDockWidget>
#include <QSignalSpy>
#include <QTest>
#include <QUndoStack>
#include <algorithm>
#include <cmath>

#include "gui_test_util.hpp"
#include "rotavg/widgets/active_subset.hpp"
#include "rotavg/widgets/dock_layout.hpp"
#include "rotavg/widgets/plot_panel.hpp"
#include "rotavg/widgets/plot_view.hpp"
#include "rotavg/widgets/subset_model.hpp"

namespace rotavg::test {
namespace {

widgets::ActiveSubset* subset_of(widgets::MainWindow& w) {
  return w.findChild<widgets::ActiveSubset*>("active_subset");
}

widgets::PlotView* plot_of(widgets::MainWindow& w) {
  w.findChild<widgets::DockLayout*>()->plot()->raise();
  widgets::PlotView* v = w.findChild<widgets::PlotPanel*>()->view();
  v->request_render();
  QTest::qWait(100);
  return v;
}

// Waits until the averages of the current subset are shown (view and plot).
bool settled(widgets::MainWindow& w) {
  widgets::ActiveSubset* s = subset_of(w);
  return QTest::qWaitFor(
      [&] {
        const auto& shown = view(w)->scene().included();
        const bool same = shown.empty() ? s->model()->all() : shown == s->model()->included();
        return !s->busy() && same;
      },
      20000);
}

// The plot's flags as a mask (all true when it has none).
std::vector<bool> plot_mask(widgets::PlotView* v) {
  const render::PlotSeries& s = v->plot().series();
  if (s.selected.empty()) return std::vector<bool>(s.x.size(), true);
  return std::vector<bool>(s.selected.begin(), s.selected.end());
}

// Drags across the plot from time t0 to t1 (with `modifiers`).
void brush(widgets::PlotView* v, double t0, double t1, Qt::KeyboardModifiers modifiers = {}) {
  const int y = v->height() / 2;
  const QPoint from(int(std::lround(v->position_of_x(t0))), y);
  const QPoint to(int(std::lround(v->position_of_x(t1))), y);
  QTest::mousePress(v, Qt::LeftButton, modifiers, from);
  QTest::mouseMove(v, QPoint((from.x() + to.x()) / 2, y));
  QTest::mouseMove(v, to);
  QTest::mouseRelease(v, Qt::LeftButton, modifiers, to);
}

TEST(PlotSubset, KeepPositiveGreysTheOtherHalfBrushNarrowsShiftAddsUndoDropsTheBand) {
  auto w = make_window();
  ASSERT_TRUE(open_and_wait(*w, data_file("pendulum-full.csv")));
  widgets::PlotView* v = plot_of(*w);
  widgets::SubsetModel* model = subset_of(*w)->model();
  EXPECT_TRUE(v->plot().series().selected.empty());  // all averaged: nothing grey

  QAction* positive = w->findChild<QAction*>("keep_positive_angle");
  ASSERT_TRUE(positive);
  positive->trigger();
  ASSERT_TRUE(settled(*w));
  ASSERT_FALSE(model->all());
  EXPECT_EQ(plot_mask(v), model->included());  // the plot greys what is left out
  const std::vector<bool> half = model->included();

  // A drag from 1 s to 3 s keeps the positive samples in that range.
  const auto& set = dataset(*w)->input.set;
  brush(v, 1.0, 3.0);
  // The rule is said where the user brushes and when they do.
  EXPECT_TRUE(v->toolTip().contains("Shift-drag")) << v->toolTip().toStdString();
  EXPECT_TRUE(status_text(*w).contains("Shift-drag adds")) << status_text(*w).toStdString();
  ASSERT_TRUE(settled(*w));
  ASSERT_TRUE(v->brush());
  const auto [x0, x1] = *v->brush();
  std::vector<bool> narrowed(set.size()), added(set.size());
  for (std::size_t i = 0; i < set.size(); ++i) {
    const bool in = set.time(i) >= x0 && set.time(i) <= x1;
    narrowed[i] = half[i] && in;
  }
  EXPECT_EQ(model->included(), narrowed);
  EXPECT_EQ(plot_mask(v), narrowed);
  EXPECT_LT(model->count(), std::size_t(std::count(half.begin(), half.end(), true)));

  // Shift-drag from 5 s to 6 s adds that range to the subset.
  brush(v, 5.0, 6.0, Qt::ShiftModifier);
  ASSERT_TRUE(settled(*w));
  ASSERT_TRUE(v->brush());
  const auto [a0, a1] = *v->brush();
  for (std::size_t i = 0; i < set.size(); ++i)
    added[i] = narrowed[i] || (set.time(i) >= a0 && set.time(i) <= a1);
  EXPECT_EQ(model->included(), added);

  // Undo: back to the narrowed subset, and the band of the undone brush goes.
  model->history()->undo();
  ASSERT_TRUE(settled(*w));
  EXPECT_EQ(model->included(), narrowed);
  EXPECT_FALSE(v->brush());
  EXPECT_FALSE(v->plot().brush());
  EXPECT_EQ(plot_mask(v), narrowed);
}

}  // namespace
}  // namespace rotavg::test
