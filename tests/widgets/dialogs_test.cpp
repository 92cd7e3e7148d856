// The window's own dialogs, driven as a user would: File > Open, Export
// Figure (file, then size), Export Results, Help > Methods, and cancelling
// each. A timer finds the modal dialog while its exec() runs.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QFileDialog>
#include <QFileInfo>
#include <QLineEdit>
#include <QSettings>
#include <QSpinBox>
#include <QTest>
#include <QTextBrowser>
#include <QTimer>
#include <functional>

#include "dialog_driver.hpp"
#include "gui_test_util.hpp"
#include "rotavg/core/methods.hpp"
#include "rotavg/render/image_compare.hpp"

using namespace rotavg;
using test::action;
using test::choose_file;
using test::on_modal_dialogs;
using test::reject;

namespace {

TEST(Dialogs, FileOpenLoadsTheChosenFile) {
  auto w = test::make_window();
  QAction* open = action(*w, "&Open…");
  ASSERT_NE(open, nullptr);
  const QString path = test::data_file("case3.csv");
  on_modal_dialogs({choose_file(path)});
  open->trigger();  // returns once the dialog is closed; the load runs on
  for (int i = 0; i < 600 && (test::load_job(*w)->busy() || !test::dataset(*w)); ++i)
    QTest::qWait(50);
  ASSERT_NE(test::dataset(*w), nullptr);
  EXPECT_EQ(test::dataset(*w)->input.set.size(), 3u);
  EXPECT_EQ(QFileInfo(QString::fromStdString(test::dataset(*w)->input.path)).fileName(),
            "case3.csv");
  // The folder is remembered for the next Open.
  EXPECT_EQ(QSettings().value("last_dir").toString(), QFileInfo(path).path());
}

TEST(Dialogs, CancelledOpenChangesNothing) {
  auto w = test::make_window();
  ASSERT_TRUE(test::open_and_wait(*w, test::data_file("case3.csv")));
  const auto before = test::dataset(*w);
  on_modal_dialogs({reject()});
  action(*w, "&Open…")->trigger();
  QTest::qWait(200);
  EXPECT_FALSE(test::load_job(*w)->busy());
  EXPECT_EQ(test::dataset(*w), before);
}

TEST(Dialogs, ExportFigureAsksForFileThenSize) {
  auto w = test::make_window();
  ASSERT_TRUE(test::open_and_wait(*w, test::data_file("case3.csv")));
  const QString path = test::temp_path("dialog-figure");  // no suffix: PNG from the filter
  QFile::remove(path + ".png");
  on_modal_dialogs({choose_file(path), [](QWidget* modal) {
                      const auto spins = modal->findChildren<QSpinBox*>();
                      EXPECT_EQ(spins.size(), 2);
                      if (spins.size() == 2) {
                        spins[0]->setValue(320);
                        spins[1]->setValue(200);
                      }
                      qobject_cast<QDialog*>(modal)->accept();
                    }});
  action(*w, "Export &Figure…")->trigger();  // returns once drawing has started
  ASSERT_TRUE(test::wait_for_figure_export(*w));
  ASSERT_TRUE(QFileInfo::exists(path + ".png"));
  const render::Image im = render::read_png((path + ".png").toStdString());
  EXPECT_EQ(im.width, 320);
  EXPECT_EQ(im.height, 200);
  // The size is remembered for the next export.
  EXPECT_EQ(QSettings().value("export/width").toInt(), 320);
}

TEST(Dialogs, CancelledFigureSizeWritesNothing) {
  auto w = test::make_window();
  ASSERT_TRUE(test::open_and_wait(*w, test::data_file("case3.csv")));
  const QString path = test::temp_path("dialog-cancelled.png");
  QFile::remove(path);
  on_modal_dialogs({choose_file(path), reject()});
  action(*w, "Export &Figure…")->trigger();
  EXPECT_FALSE(QFileInfo::exists(path));
}

TEST(Dialogs, ExportResultsWritesTheChosenFile) {
  auto w = test::make_window();
  ASSERT_TRUE(test::open_and_wait(*w, test::data_file("case3.csv")));
  const QString path = test::temp_path("dialog-results.csv");
  QFile::remove(path);
  on_modal_dialogs({choose_file(path)});
  action(*w, "Export &Results…")->trigger();
  QFile f(path);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  const QString csv = QString::fromUtf8(f.readAll());
  for (const auto& m : method_catalog()) EXPECT_TRUE(csv.contains(QString::fromStdString(m.id)));
}

TEST(Dialogs, HelpNamesEveryMethodWithItsEquation) {
  auto w = test::make_window();
  QString shown;
  on_modal_dialogs({[&shown](QWidget* modal) {
    if (auto* text = modal->findChild<QTextBrowser*>()) shown = text->toPlainText();
    qobject_cast<QDialog*>(modal)->reject();  // what its Close button does
  }});
  action(*w, "&Methods…")->trigger();
  ASSERT_FALSE(shown.isEmpty());
  for (const auto& m : method_catalog()) {
    EXPECT_TRUE(shown.contains(QString::fromStdString(m.id))) << m.id;
    EXPECT_TRUE(shown.contains(QString::fromStdString(m.equation))) << m.id << " " << m.equation;
  }
}

}  // namespace
