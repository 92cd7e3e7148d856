// What a desktop data tool is expected to do, and the window at any size
// (issue 27): a long warning never widens the window; a live resize across
// DockLayout::kNarrow switches between the tabbed and the wide layout and
// back, each as the user left it; the methods table's method column stays
// in view while its other columns scroll; File > Open lists marker files with four
// filters and starts in the last folder or the samples; Help > Keyboard
// Shortcuts and About; Copy gives the selected rows as TSV at full
// precision; the wheel zooms towards the cursor; Invert is disabled with
// nothing excluded, and a refused change says so in a sentence.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QClipboard>
#include <QDockWidget>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QScreen>
#include <QScrollBar>
#include <QSettings>
#include <QTableWidget>
#include <QTest>
#include <QTextBrowser>
#include <QWheelEvent>
#include <cmath>

#include "dialog_driver.hpp"
#include "gui_test_util.hpp"
#include "rotavg/core/methods.hpp"
#include "rotavg/core/rotation.hpp"
#include "rotavg/widgets/active_subset.hpp"
#include "rotavg/widgets/dock_layout.hpp"
#include "rotavg/widgets/subset_model.hpp"

namespace rotavg::test {
namespace {

widgets::DockLayout* docks(widgets::MainWindow& w) { return w.findChild<widgets::DockLayout*>(); }

bool tabbed(widgets::MainWindow& w) {
  widgets::DockLayout* d = docks(w);
  return w.tabifiedDockWidgets(d->methods()).contains(d->display());
}

// A user's resize: the window manager's configure, then the layout rests.
void user_resize(widgets::MainWindow& w, int width, int height) {
  w.resize(width, height);
  QTest::qWait(400);
}

TEST(WindowSize, ALongWarningDoesNotWidenTheWindow) {
  auto w = make_window();
  w->resize(1500, 950);
  QTest::qWait(200);
  // The marker file under a 200-character name, opened with a --format it
  // ignores: the warning names the file, in the Data panel's summary line.
  const QString path = temp_path(QString(200, 'w') + ".c3d");
  QFile::remove(path);
  ASSERT_TRUE(QFile::copy(data_file("pendulum-markers.c3d"), path));
  io::ReadOptions o;
  o.format = "quat-wxyz";
  ASSERT_TRUE(open_and_wait(*w, path, o)) << last_load_error().toStdString();
  ASSERT_TRUE(dataset(*w) && !dataset(*w)->input.warnings.empty());
  QTest::qWait(300);
  EXPECT_LE(w->frameGeometry().width(), 1500 + 40);
  EXPECT_LE(w->minimumSizeHint().width(), 1100);
  // And it can be made smaller still: the compact layout's width.
  user_resize(*w, 800, 600);
  EXPECT_LE(w->width(), 820);
}

// Also run at QT_SCALE_FACTOR=2 (widgets.Dpr2.*): 960x600 logical pixels.
TEST(WindowSize, ANewWindowFitsTheScreen) {
  QSettings().clear();
  widgets::MainWindow w;
  w.show();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(&w, 10000));
  QTest::qWait(300);
  const QRect room = w.screen()->availableGeometry();
  EXPECT_LE(w.width(), room.width()) << room.width();
  EXPECT_LE(w.height(), room.height()) << room.height();
  if (room.width() >= 1600) {
    EXPECT_EQ(w.width(), 1500);  // the default where it fits
  }
}

TEST(WindowSize, ALiveResizeSwitchesLayoutsAndKeepsWhatTheUserMoved) {
  auto w = make_window();
  user_resize(*w, 1500, 950);
  w->reset_layout();
  QTest::qWait(200);
  widgets::DockLayout* d = docks(*w);
  ASSERT_FALSE(tabbed(*w));
  // The user moves Display to the left in the wide layout.
  w->addDockWidget(Qt::LeftDockWidgetArea, d->display());
  QTest::qWait(100);
  ASSERT_EQ(w->dockWidgetArea(d->display()), Qt::LeftDockWidgetArea);
  for (const QSize small : {QSize(800, 600), QSize(1000, 700)}) {
    user_resize(*w, small.width(), small.height());
    EXPECT_TRUE(tabbed(*w)) << small.width();
    EXPECT_GE(view(*w)->width(), w->width() * 9 / 10) << small.width();
    EXPECT_FALSE(d->squeezed()) << small.width();
    user_resize(*w, 1500, 950);
    EXPECT_FALSE(tabbed(*w)) << small.width();
    EXPECT_EQ(w->dockWidgetArea(d->display()), Qt::LeftDockWidgetArea)
        << "the wide layout as the user left it";
  }
}

TEST(WindowSize, TheMethodNamesStayInViewWhileTheTableScrollsSideways) {
  auto w = make_window();
  user_resize(*w, 1500, 950);
  w->reset_layout();
  ASSERT_TRUE(open_and_wait(*w, data_file("case3.csv")));
  QTableWidget* table = methods_panel(*w)->table();
  // A methods panel narrower than its columns (as at 1600 px with the hinge
  // column, or after the user drags the splitter).
  w->resizeDocks({docks(*w)->methods()}, {420}, Qt::Horizontal);
  QTest::qWait(300);
  QScrollBar* sideways = table->horizontalScrollBar();
  ASSERT_GT(sideways->maximum(), 0) << "the table fits: nothing to scroll";
  sideways->setValue(sideways->maximum());  // to the "to hinge" column
  QTest::qWait(100);
  auto* frozen = table->findChild<QTableView*>("frozen_column");
  ASSERT_NE(frozen, nullptr);
  EXPECT_TRUE(frozen->isVisible());
  EXPECT_EQ(frozen->geometry().left(), table->frameWidth());
  EXPECT_EQ(frozen->width(), table->columnWidth(widgets::MethodsPanel::Method));
  const int row = widgets::MethodsPanel::row_of("ri-rv");
  const QModelIndex at =
      frozen->indexAt(QPoint(frozen->width() / 2, frozen->rowViewportPosition(row) + 3));
  EXPECT_EQ(at.data().toString(), "ri-rv");
  EXPECT_EQ(at.column(), int(widgets::MethodsPanel::Method));
  // Its rows are the table's: selecting one selects it in both.
  table->selectRow(row);
  EXPECT_TRUE(frozen->selectionModel()->isRowSelected(row, {}));
}

TEST(Desktop, CopyGivesTheSelectedRowAsTsvAtFullPrecision) {
  auto w = make_window();
  ASSERT_TRUE(open_and_wait(*w, data_file("case2.csv")));
  QTableView* samples = sample_table(*w);
  samples->selectRow(7);
  QAction* copy = samples->findChild<QAction*>("copy_samples");
  ASSERT_NE(copy, nullptr);
  EXPECT_EQ(samples->contextMenuPolicy(), Qt::ActionsContextMenu);
  QApplication::clipboard()->clear();
  samples->setFocus();
  QTest::keyClick(samples, Qt::Key_C, Qt::ControlModifier);
  const QStringList lines = QApplication::clipboard()->text().split('\n', Qt::SkipEmptyParts);
  ASSERT_EQ(lines.size(), 2) << QApplication::clipboard()->text().toStdString();
  const QStringList header = lines[0].split('\t'), row = lines[1].split('\t');
  ASSERT_EQ(header.size(), row.size());
  const int x = int(header.indexOf(QString::fromUtf8("φx (rad)")));
  ASSERT_GE(x, 0) << lines[0].toStdString();
  const Vec3 phi = rotvec_from_quat(dataset(*w)->input.set.rotations[7]);
  EXPECT_EQ(row[x].toDouble(), phi.x()) << row[x].toStdString();  // every bit
  EXPECT_EQ(row[0], "7");

  // The methods table: the selected method's row, its angle in full.
  QTableWidget* methods = methods_panel(*w)->table();
  const int r = widgets::MethodsPanel::row_of("ri-rv");
  methods->selectRow(r);
  QApplication::clipboard()->clear();
  methods->findChild<QAction*>("copy_methods")->trigger();
  const QStringList m = QApplication::clipboard()->text().split('\n', Qt::SkipEmptyParts);
  ASSERT_EQ(m.size(), 2);
  EXPECT_TRUE(m[1].startsWith("ri-rv\t")) << m[1].toStdString();
  const QString shown = methods->item(r, widgets::MethodsPanel::AngleRad)->text();
  const int k = int(m[0].split('\t').indexOf("angle (rad)"));
  ASSERT_GE(k, 0) << m[0].toStdString();
  const QString full = m[1].split('\t')[k];
  EXPECT_GT(full.size(), shown.size()) << full.toStdString();
  EXPECT_NEAR(full.toDouble(), shown.toDouble(), 5e-7);
}

TEST(Desktop, TheWheelZoomsTowardsTheCursor) {
  auto w = make_window();
  ASSERT_TRUE(open_and_wait(*w, data_file("case3.csv")));
  widgets::SceneView* v = view(*w);
  const double dpr = v->devicePixelRatioF();
  const int dev_w = int(std::lround(v->width() * dpr)), dev_h = int(std::lround(v->height() * dpr));
  // The sample farthest from the middle of the view.
  std::size_t k = 0;
  double far = -1;
  for (std::size_t i = 0; i < 3; ++i) {
    const auto d = v->display_position(i);
    ASSERT_TRUE(d);
    const double r = std::hypot(d->x() - dev_w / 2.0, d->y() - dev_h / 2.0);
    if (r > far) far = r, k = i;
  }
  ASSERT_GT(far, 40 * dpr);
  const QPoint before = *v->display_position(k);
  const QPoint other_before = *v->display_position((k + 1) % 3);
  const double spread_before =
      std::hypot(other_before.x() - before.x(), other_before.y() - before.y());
  const QPointF logical(before.x() / dpr, (dev_h - 1 - before.y()) / dpr);
  for (int turn = 0; turn < 3; ++turn) {
    QWheelEvent wheel(logical, v->mapToGlobal(logical), {}, QPoint(0, 120), Qt::NoButton, {},
                      Qt::NoScrollPhase, false);
    ASSERT_TRUE(frame_after(*w, [&] { QApplication::sendEvent(v, &wheel); }));
  }
  const QPoint after = *v->display_position(k);
  // Zoomed in (the other samples moved away) with this one under the cursor.
  EXPECT_LE(std::hypot(after.x() - before.x(), after.y() - before.y()), 3 * dpr)
      << before.x() << "," << before.y() << " -> " << after.x() << "," << after.y();
  const std::size_t other = (k + 1) % 3;
  const auto apart = [&](const QPoint& a) {
    const QPoint b = *v->display_position(other);
    return std::hypot(b.x() - a.x(), b.y() - a.y());
  };
  EXPECT_GT(apart(after), spread_before * 1.2);
}

TEST(Desktop, OpenDialogListsMarkersWithFourFiltersInTheSamplesFolder) {
  QSettings().remove("last_dir");
  auto w = make_window();
  QStringList filters;
  QString folder;
  on_modal_dialogs({[&](QWidget* modal) {
    if (auto* dlg = qobject_cast<QFileDialog*>(modal)) {
      filters = dlg->nameFilters();
      folder = dlg->directory().absolutePath();
    }
    qobject_cast<QDialog*>(modal)->reject();
  }});
  action(*w, "&Open…")->trigger();
  ASSERT_EQ(filters.size(), 4) << filters.join(" | ").toStdString();
  for (const char* glob : {"*.csv", "*.c3d", "*.trc", "*.npy", "*.npz", "*.mat"})
    EXPECT_TRUE(filters.first().contains(glob)) << glob;  // the default filter
  EXPECT_TRUE(filters[1].startsWith("Markers"));
  EXPECT_TRUE(filters[2].startsWith("Arrays"));
  EXPECT_EQ(filters[3], "All files (*)");
  EXPECT_EQ(QFileInfo(folder).canonicalFilePath(),
            QFileInfo(QFileInfo(widgets::sample_path("case1")).path()).canonicalFilePath());
  // Once a file is opened, its folder is the next start.
  QSettings().setValue("last_dir", QFileInfo(temp_path("x")).path());
  on_modal_dialogs({[&](QWidget* modal) {
    if (auto* dlg = qobject_cast<QFileDialog*>(modal)) folder = dlg->directory().absolutePath();
    qobject_cast<QDialog*>(modal)->reject();
  }});
  action(*w, "&Open…")->trigger();
  EXPECT_EQ(folder, QFileInfo(temp_path("x")).path());
}

TEST(Desktop, KeyboardShortcutsListsTheWindowsKeysAndAboutEveryMethod) {
  auto w = make_window();
  QString shown;
  on_modal_dialogs({[&shown](QWidget* modal) {
    if (auto* text = modal->findChild<QTextBrowser*>()) shown = text->toPlainText();
    qobject_cast<QDialog*>(modal)->reject();
  }});
  QAction* keys = action(*w, "&Keyboard Shortcuts…");
  ASSERT_NE(keys, nullptr);
  keys->trigger();
  for (const char* key : {"Ctrl+O", "Ctrl+E", "Ctrl+Shift+E", "Ctrl+Z", "Del"})
    EXPECT_TRUE(shown.contains(key)) << key << " in " << shown.toStdString();
  EXPECT_TRUE(shown.contains("Open")) << shown.toStdString();
  EXPECT_TRUE(shown.contains("Shift + Ctrl + left drag"));
  QString about;
  on_modal_dialogs({[&about](QWidget* modal) {
    if (auto* box = qobject_cast<QMessageBox*>(modal)) about = box->text();
    qobject_cast<QDialog*>(modal)->reject();
  }});
  action(*w, "&About rotavg")->trigger();
  ASSERT_FALSE(about.isEmpty());
  for (const MethodInfo& m : method_catalog())
    EXPECT_TRUE(about.contains(QString::fromStdString(m.id))) << m.id;
}

TEST(Desktop, InvertIsDisabledWithNothingExcludedAndARefusalIsASentence) {
  auto w = make_window();
  ASSERT_TRUE(open_and_wait(*w, data_file("case2.csv")));
  QAction* invert = w->findChild<QAction*>("invert_inclusion");
  ASSERT_NE(invert, nullptr);
  EXPECT_FALSE(invert->isEnabled());
  widgets::SubsetModel* model = w->findChild<widgets::ActiveSubset*>("active_subset")->model();
  model->set_picked({0, 1});
  w->findChild<QAction*>("exclude_selected")->trigger();
  EXPECT_TRUE(invert->isEnabled());
  w->findChild<QAction*>("include_all")->trigger();
  EXPECT_FALSE(invert->isEnabled());
  QString refused;
  QObject::connect(model, &widgets::SubsetModel::refused, [&](const QString& m) { refused = m; });
  EXPECT_FALSE(model->exclude_outside({}));
  EXPECT_EQ(refused,
            "Keep 0 samples: no sample would be left to average; the subset is unchanged.");
}

}  // namespace
}  // namespace rotavg::test
