// The window's layout as a new user meets it (issue 10): at 800x600 the
// panels are tabs under a view of the window's width; at 1500x950 Methods and
// Data share the bottom and Display is at the right; a saved layout that would
// squeeze the view is replaced by the default; View > Reset Layout restores
// it; the "#" column fits six-digit indices.
#include <gtest/gtest.h>

#include <QAction>
#include <QDockWidget>
#include <QHeaderView>
#include <QSettings>
#include <QTableView>
#include <QTest>
#include <fstream>

#include "gui_test_util.hpp"
#include "rotavg/widgets/dock_layout.hpp"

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

}  // namespace
}  // namespace rotavg::test
