// The window's layout as a new user meets it (issue 10): at 800x600 the
// panels are tabs under a view of the window's width; at 1500x950 Methods and
// Data share the bottom and Display is at the right; a saved layout that would
// squeeze the view is replaced by the default; View > Reset Layout restores
// it; the "#" column fits six-digit indices; the data table's columns stay in
// view, the input column taking the width they leave.
#include <gtest/gtest.h>

#include <QAction>
#include <QDockWidget>
#include <QHeaderView>
#include <QScrollBar>
#include <QSettings>
#include <QTableView>
#include <QTableWidget>
#include <QTest>
#include <algorithm>
#include <fstream>

#include "gui_test_util.hpp"
#include "rotavg/widgets/dock_layout.hpp"
#include "rotavg/widgets/methods_panel.hpp"
#include "rotavg/widgets/sample_model.hpp"

namespace rotavg::test {
namespace {

widgets::DockLayout* docks(widgets::MainWindow& w) { return w.findChild<widgets::DockLayout*>(); }

void settle(widgets::MainWindow& w, int width, int height) {
  w.resize(width, height);
  w.reset_layout();
  QTest::qWait(200);
}

TEST(Layout, NarrowWindowsGetTabsUnderAViewOfFullWidth) {
  auto w = make_window();
  settle(*w, 800, 600);
  widgets::DockLayout* d = docks(*w);
  ASSERT_NE(d, nullptr);
  const auto tabs = w->tabifiedDockWidgets(d->methods());
  EXPECT_TRUE(tabs.contains(d->data()));
  EXPECT_TRUE(tabs.contains(d->display()));
  EXPECT_GE(view(*w)->width(), w->width() * 9 / 10);
  EXPECT_GE(view(*w)->height(), w->height() / 3);
  EXPECT_FALSE(d->squeezed());
}

// The nine methods' rows do not squeeze a small window's view: the table keeps
// three rows and scrolls, and the view keeps over a third of the height (it had
// a quarter), at least 45% in larger windows. Where
// there is room every row is in view.
TEST(Layout, TheMethodsTableScrollsInASmallWindowAndShowsEveryRowInALargeOne) {
  auto w = make_window();
  ASSERT_TRUE(open_and_wait(*w, data_file("case3.csv")));  // with caveats under the table
  auto* table = methods_panel(*w)->findChild<QTableWidget*>();
  ASSERT_NE(table, nullptr);
  const int rows = table->rowCount();
  ASSERT_GE(rows, 9);
  settle(*w, 800, 600);
  docks(*w)->methods()->raise();
  QTest::qWait(100);
  EXPECT_GE(view(*w)->height(), w->height() * 38 / 100);
  EXPECT_GE(table->viewport()->height(), 3 * table->verticalHeader()->defaultSectionSize());
  EXPECT_GT(table->verticalScrollBar()->maximum(), 0);
  for (const QSize size : {QSize(1500, 950), QSize(2560, 1440)}) {
    settle(*w, size.width(), size.height());
    EXPECT_GE(table->viewport()->height(), table->verticalHeader()->length())
        << size.width() << "x" << size.height();
    EXPECT_GE(view(*w)->height(), w->height() * 45 / 100) << size.width() << "x" << size.height();
  }
}

TEST(Layout, WideWindowsGetDisplayAtTheRight) {
  auto w = make_window();
  settle(*w, 1500, 950);
  widgets::DockLayout* d = docks(*w);
  EXPECT_EQ(w->dockWidgetArea(d->display()), Qt::RightDockWidgetArea);
  EXPECT_EQ(w->dockWidgetArea(d->data()), Qt::BottomDockWidgetArea);
  EXPECT_TRUE(w->tabifiedDockWidgets(d->methods()).isEmpty());
  EXPECT_GE(view(*w)->width(), w->width() / 2);
  EXPECT_FALSE(d->squeezed());
}

TEST(Layout, ResetLayoutUndoesTheUsersChanges) {
  auto w = make_window();
  settle(*w, 1500, 950);
  widgets::DockLayout* d = docks(*w);
  d->display()->setFloating(true);
  d->methods()->hide();
  d->reset_action()->trigger();
  QTest::qWait(100);
  EXPECT_FALSE(d->display()->isFloating());
  EXPECT_TRUE(d->methods()->isVisible());
  EXPECT_EQ(w->dockWidgetArea(d->display()), Qt::RightDockWidgetArea);
}

TEST(Layout, ASqueezingSavedLayoutIsReplacedByTheDefault) {
  {
    auto w = make_window();
    settle(*w, 1500, 950);
    widgets::DockLayout* d = docks(*w);
    w->resizeDocks({d->methods()}, {880}, Qt::Vertical);  // the view all but gone
    w->resizeDocks({d->display()}, {1200}, Qt::Horizontal);
    QTest::qWait(100);
    ASSERT_TRUE(d->squeezed());
    w->close();  // saves the settings
  }
  auto again = std::make_unique<widgets::MainWindow>();
  again->show();
  QTest::qWait(200);
  EXPECT_FALSE(docks(*again)->squeezed());
  EXPECT_GE(view(*again)->height(), again->height() / 3);
}

TEST(Layout, IndexColumnFitsSixDigitIndices) {
  const QString path = temp_path("200k.csv");
  {
    std::ofstream out(path.toStdString());
    out << "qw,qx,qy,qz\n";
    for (int i = 0; i < 200000; ++i) out << "1,0,0,0\n";
  }
  auto w = make_window();
  ASSERT_TRUE(open_and_wait(*w, path)) << last_load_error().toStdString();
  QTableView* t = sample_table(*w);
  const int needed = t->fontMetrics().horizontalAdvance("199999");
  EXPECT_GT(t->columnWidth(widgets::SampleModel::Index), needed);
}

// The right edge of column `c` in the table's viewport coordinates.
int right_edge(const QTableView& t, int c) {
  return t.horizontalHeader()->sectionViewportPosition(c) + t.columnWidth(c);
}

TEST(Layout, DataColumnsStayInViewAndTheInputTakesTheFreeWidth) {
  using widgets::SampleModel;
  auto w = make_window();
  ASSERT_TRUE(open_and_wait(*w, data_file("case2.csv")));
  QTableView* t = sample_table(*w);
  int input_needs = 0;  // the widest input text of the first rows
  for (int r = 0; r < 10; ++r)
    input_needs =
        std::max(input_needs, t->fontMetrics().horizontalAdvance(
                                  t->model()->index(r, SampleModel::Input).data().toString()));
  for (const QSize size : {QSize(800, 600), QSize(1500, 950), QSize(2560, 1440)}) {
    settle(*w, size.width(), size.height());
    docks(*w)->data()->raise();  // a tab at 800x600
    QTest::qWait(100);
    // Every derived column is whole, the residual last; the input (a
    // quaternion here) is not elided either.
    EXPECT_LE(right_edge(*t, SampleModel::ResidualDeg), t->viewport()->width())
        << size.width() << "x" << size.height();
    EXPECT_GE(t->columnWidth(SampleModel::Input), input_needs)
        << size.width() << "x" << size.height();
  }
}

}  // namespace
}  // namespace rotavg::test
