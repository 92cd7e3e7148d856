// Export Figure and Export Results as a user meets them: a failure says what
// failed and why (and nothing about the data set), a vector figure of very
// many points is questioned first, and a running export leaves the window
// responsive and can be cancelled, leaving no file behind.
#include <gtest/gtest.h>

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QDialog>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QSpinBox>
#include <QStatusBar>
#include <QTest>
#include <QTimer>
#include <algorithm>

#include "dialog_driver.hpp"
#include "gui_test_util.hpp"
#include "rotavg/core/generators.hpp"
#include "rotavg/core/io/write_rotations.hpp"
#include "rotavg/render/image_compare.hpp"
#include "rotavg/widgets/figure_job.hpp"

using namespace rotavg;
using test::action;
using test::choose_file;
using test::on_modal_dialogs;

namespace {

using test::status_text;

// A step: the next modal dialog must be the window's error box (shown
// window-modal, not blocking); keeps its text and closes it.
std::function<void(QWidget*)> take_error(QString* text) {
  return [text](QWidget* modal) {
    auto* box = qobject_cast<QMessageBox*>(modal);
    if (box && box->icon() == QMessageBox::Critical) {
      *text = box->text() + "\n" + box->informativeText();
      box->close();
      return;
    }
    ADD_FAILURE() << "expected the error box, got " << modal->metaObject()->className();
    if (auto* dlg = qobject_cast<QDialog*>(modal)) dlg->reject();
  };
}

// Lets the event loop run until `text` is set (or 5 s).
void wait_for(const QString& text) {
  for (int i = 0; i < 250 && text.isEmpty(); ++i) QTest::qWait(20);
}

// Exports through `action` to `bad`, a path under a regular file (no
// permission bits involved: tests run as root): the error box and the status
// line name the file and the reason, and nothing else.
void expect_refused_with_its_reason(widgets::MainWindow& w, const QString& action_text,
                                    const QString& bad) {
  QString error;
  on_modal_dialogs({choose_file(bad), take_error(&error)});
  action(w, action_text)->trigger();
  wait_for(error);
  EXPECT_TRUE(error.contains(bad)) << error.toStdString();
  EXPECT_TRUE(error.contains("not a directory", Qt::CaseInsensitive)) << error.toStdString();
  EXPECT_FALSE(error.contains("data set")) << error.toStdString();
  const QString status = status_text(w);
  EXPECT_TRUE(status.contains(bad)) << status.toStdString();
  EXPECT_FALSE(status.contains("written")) << status.toStdString();
  EXPECT_FALSE(status.contains("data set")) << status.toStdString();
}

std::function<void(QWidget*)> accept_size(int width, int height) {
  return [=](QWidget* modal) {
    const auto spins = modal->findChildren<QSpinBox*>();
    if (spins.size() == 2) {
      spins[0]->setValue(width);
      spins[1]->setValue(height);
    } else {
      ADD_FAILURE() << "expected the figure size dialog, got " << modal->metaObject()->className();
    }
    if (auto* dlg = qobject_cast<QDialog*>(modal)) dlg->accept();
  };
}

// A step on the large-vector warning: clicks the button with this text.
std::function<void(QWidget*)> answer_warning(const QString& button, bool* seen) {
  return [=](QWidget* modal) {
    auto* box = qobject_cast<QMessageBox*>(modal);
    if (!box || box->objectName() != "large_vector_warning") {
      ADD_FAILURE() << "expected the large-vector warning, got "
                    << modal->metaObject()->className();
      if (auto* dlg = qobject_cast<QDialog*>(modal)) dlg->reject();
      return;
    }
    *seen = true;
    for (QAbstractButton* b : box->buttons())
      if (b->text() == button) return b->click();
    ADD_FAILURE() << "no button " << button.toStdString();
    box->reject();
  };
}

// 2·10^5 samples of the paper's case 2, written once for the test program.
QString large_set() {
  const QString path = test::temp_path("case2-200k.csv");
  if (!QFileInfo::exists(path)) {
    Case2Options o;
    o.count = 200000;
    io::write_rotations_file(path.toStdString(), generate_case2(o), "quat-wxyz", "");
  }
  return path;
}

// The entries of `dir` whose names contain `part`.
QStringList entries_with(const QString& dir, const QString& part) {
  return QDir(dir)
      .entryList(QDir::AllEntries | QDir::Hidden | QDir::System | QDir::NoDotAndDotDot)
      .filter(part);
}

TEST(Export, FailedFigureExportNamesTheFileAndTheReasonOnly) {
  auto w = test::make_window();
  ASSERT_TRUE(test::open_and_wait(*w, test::data_file("case3.csv")));
  // First a figure that is written: its status line must not outlive a failure.
  const QString good = test::temp_path("export-good.png");
  QFile::remove(good);
  on_modal_dialogs({choose_file(good), accept_size(320, 240)});
  action(*w, "Export &Figure…")->trigger();
  ASSERT_TRUE(test::wait_for_figure_export(*w));
  ASSERT_TRUE(QFileInfo::exists(good));
  ASSERT_TRUE(status_text(*w).contains("export-good.png")) << status_text(*w).toStdString();

  // No size dialog: the path is refused at once.
  expect_refused_with_its_reason(*w, "Export &Figure…", good + "/figure.png");
}

// The exported figure is drawn from the view's camera, lens included: a
// parallel view (+z) exports as `rotavg render --view +z` draws it.
TEST(Export, ExportedFigureKeepsTheViewsParallelCamera) {
  auto w = test::make_window();
  const QString data = test::data_file("case1.csv");
  ASSERT_TRUE(test::open_and_wait(*w, data));
  ASSERT_TRUE(test::frame_after(*w, [&] { w->apply_view("+z"); }));
  const QString gui_png = test::temp_path("export-plus-z.png");
  const QString ref_png = test::temp_path("cli-plus-z.png");
  test::figure_export(*w)->export_to(gui_png, 640, 480);
  const test_support::RunResult cli = test::run(
      ROTAVG_CLI, {"render", data, "-o", ref_png, "--size", "640x480", "--view", "+z"}, 120000);
  ASSERT_FALSE(cli.timed_out);
  ASSERT_EQ(cli.exit_code, 0) << cli.err;
  const render::CompareResult c = render::compare_images(render::read_png(ref_png.toStdString()),
                                                         render::read_png(gui_png.toStdString()));
  EXPECT_TRUE(c.passed) << c.differing << " differing pixels";
}

TEST(Export, FailedResultsExportNamesTheFileAndTheReasonOnly) {
  auto w = test::make_window();
  ASSERT_TRUE(test::open_and_wait(*w, test::data_file("case3.csv")));
  const QString good = test::temp_path("export-good.json");
  QFile::remove(good);
  on_modal_dialogs({choose_file(good)});
  action(*w, "Export &Results…")->trigger();
  ASSERT_TRUE(QFileInfo::exists(good));
  ASSERT_TRUE(status_text(*w).contains("export-good.json")) << status_text(*w).toStdString();
  expect_refused_with_its_reason(*w, "Export &Results…", good + "/results.json");
}

TEST(Export, LargeVectorFigureIsQuestionedAndCanBeCancelled) {
  auto w = test::make_window();
  ASSERT_TRUE(test::open_and_wait(*w, large_set(), {}, 120000));
  const QString path = test::temp_path("large-cancelled.svg");
  QFile::remove(path);
  bool warned = false;
  on_modal_dialogs({choose_file(path), answer_warning("Cancel", &warned)});
  action(*w, "Export &Figure…")->trigger();
  EXPECT_TRUE(warned);
  EXPECT_TRUE(test::wait_for_figure_export(*w));
  EXPECT_FALSE(QFileInfo::exists(path));
  EXPECT_TRUE(entries_with(QFileInfo(path).path(), "large-cancelled").isEmpty());

  // "Export as PNG": the same name as .png, and no SVG.
  warned = false;
  on_modal_dialogs(
      {choose_file(path), answer_warning("Export as PNG", &warned), accept_size(400, 300)});
  action(*w, "Export &Figure…")->trigger();
  EXPECT_TRUE(warned);
  ASSERT_TRUE(test::wait_for_figure_export(*w));
  const QString png = test::temp_path("large-cancelled.png");
  ASSERT_TRUE(QFileInfo::exists(png));
  EXPECT_EQ(render::read_png(png.toStdString()).width, 400);
  EXPECT_FALSE(QFileInfo::exists(path));
  QFile::remove(png);
}

// "Export Thinned": every k-th sample drawn, at most vector_point_limit, the
// averages of all; the legend says so, and the file is the command line's
// `rotavg render --max-points`.
TEST(Export, LargeVectorFigureCanBeThinned) {
  auto w = test::make_window();
  ASSERT_TRUE(test::open_and_wait(*w, large_set(), {}, 120000));
  const QString path = test::temp_path("large-thinned.svg");
  QFile::remove(path);
  bool warned = false;
  on_modal_dialogs(
      {choose_file(path), answer_warning("Export Thinned", &warned), accept_size(800, 600)});
  action(*w, "Export &Figure…")->trigger();
  EXPECT_TRUE(warned);
  ASSERT_TRUE(test::wait_for_figure_export(*w, 300000));
  QFile svg(path);
  ASSERT_TRUE(svg.open(QIODevice::ReadOnly));
  const QByteArray text = svg.readAll();
  EXPECT_TRUE(text.contains("Every 2nd of the 200000 samples")) << "no thinning note";
  EXPECT_TRUE(text.contains("drawn (100000)"));
  // Every dot is a path of its own: 10^5 of them, not 2*10^5.
  const qsizetype dots = text.count("<path");
  EXPECT_GT(dots, 100000);
  EXPECT_LT(dots, 150000);
  QFile::remove(path);
}

TEST(Export, RunningExportKeepsTheWindowAnsweringAndCancelLeavesNoFile) {
  auto w = test::make_window();
  ASSERT_TRUE(test::open_and_wait(*w, large_set(), {}, 120000));
  const QString path = test::temp_path("large-running.svg");
  QFile::remove(path);
  const QStringList temp_before = entries_with(QDir::tempPath(), "rotavg-figure-");

  // The longest pause of the event loop from the click on Export All on.
  QElapsedTimer beat;
  qint64 longest_gap = 0;
  QTimer heartbeat;
  QObject::connect(&heartbeat, &QTimer::timeout,
                   [&] { longest_gap = std::max(longest_gap, beat.restart()); });
  bool warned = false;
  on_modal_dialogs({choose_file(path), answer_warning("Export All", &warned), [&](QWidget* modal) {
                      accept_size(800, 600)(modal);
                      beat.start();
                      heartbeat.start(20);
                    }});
  action(*w, "Export &Figure…")->trigger();  // returns once drawing has started
  ASSERT_TRUE(warned);
  auto* job = w->findChild<widgets::FigureJob*>();
  ASSERT_NE(job, nullptr);
  ASSERT_TRUE(job->busy()) << "the export ran inside the click";

  // The progress dialog, once the renderer is at work, then its Cancel.
  QProgressDialog* progress = nullptr;
  for (int i = 0; i < 3000 && job->busy(); ++i) {
    progress = w->findChild<QProgressDialog*>("figure_progress");
    if (progress && progress->isVisible() && progress->labelText().contains("Drawing")) break;
    QTest::qWait(10);
  }
  ASSERT_TRUE(progress && progress->isVisible());
  test::screenshot("gui-export-progress.png");
  beat.restart();  // the screenshot's own time is not the export's
  QTest::qWait(500);
  ASSERT_TRUE(job->busy()) << "the export ended before it could be cancelled";
  auto* cancel = progress->findChild<QPushButton*>();
  ASSERT_NE(cancel, nullptr);
  QTest::mouseClick(cancel, Qt::LeftButton);
  ASSERT_TRUE(test::wait_for_figure_export(*w, 10000));
  heartbeat.stop();

  EXPECT_LT(longest_gap, 500) << "the window stopped answering for " << longest_gap << " ms";
  EXPECT_FALSE(QFileInfo::exists(path));
  EXPECT_TRUE(entries_with(QFileInfo(path).path(), "large-running").isEmpty());
  EXPECT_EQ(entries_with(QDir::tempPath(), "rotavg-figure-"), temp_before);
  EXPECT_TRUE(status_text(*w).contains("cancelled", Qt::CaseInsensitive))
      << status_text(*w).toStdString();
  EXPECT_TRUE(action(*w, "Export &Figure…")->isEnabled());
}

}  // namespace
