// The format dialog's weights chooser: a column named weight is chosen
// without asking, "none" ignores it, any header column can be chosen, and the
// window's results then match `rotavg average --weights` (issue 10).
#include "rotavg/widgets/format_dialog.hpp"

#include <gtest/gtest.h>

#include <QCheckBox>
#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QMessageBox>
#include <QPlainTextEdit>
#include <QSignalSpy>
#include <QTest>
#include <nlohmann/json.hpp>
#include <string>

#include "gui_test_util.hpp"
#include "rotavg/core/io/read_rotations.hpp"
#include "rotavg/core/methods.hpp"

using namespace rotavg;

namespace {

QString write_weighted_file() {
  const QString path = test::temp_path("weighted-dialog.csv");
  QFile f(path);
  f.open(QIODevice::WriteOnly);
  f.write(
      "qw,qx,qy,qz,weight,other\n1,0,0,0,1,5\n0.70710678118654757,0,0,0.70710678118654757,3,1\n");
  return path;
}

QString verdict_of(const widgets::FormatDialog& d) {
  QString all;
  for (const QLabel* l : d.findChildren<QLabel*>()) all += l->text() + "\n";
  return all;
}

TEST(FormatDialog, OffersEveryColumnAsWeightsAndPicksWeightByDefault) {
  const QString path = write_weighted_file();
  widgets::FormatDialog dlg(path, io::ReadOptions{});
  auto* weights = dlg.findChild<QComboBox*>("weights");
  ASSERT_NE(weights, nullptr);
  // automatic, none, then the six header columns.
  ASSERT_EQ(weights->count(), 8);
  EXPECT_TRUE(weights->itemText(7).contains("other"));
  EXPECT_TRUE(dlg.options().weights_column.empty());  // automatic
  EXPECT_TRUE(verdict_of(dlg).contains("Weighted by weight")) << verdict_of(dlg).toStdString();

  weights->setCurrentIndex(weights->findData(QString("none")));
  EXPECT_EQ(dlg.options().weights_column, "none");
  EXPECT_TRUE(verdict_of(dlg).contains("Unweighted"));

  weights->setCurrentIndex(weights->findData(QString("other")));
  EXPECT_EQ(dlg.options().weights_column, "other");
  EXPECT_TRUE(verdict_of(dlg).contains("Weighted by other"));
}

TEST(FormatDialog, TheWindowAveragesWithTheWeightsAsTheCommandLineDoes) {
  const QString path = write_weighted_file();
  auto w = test::make_window();
  ASSERT_TRUE(test::open_and_wait(*w, path));
  const auto& set = test::dataset(*w)->input.set;
  ASSERT_TRUE(set.weighted());
  EXPECT_EQ(set.weights, (std::vector<double>{1.0, 3.0}));
  // The data summary says so, in plain sight.
  QString summaries;
  for (const QLabel* l : w->findChildren<QLabel*>()) summaries += l->text();
  EXPECT_TRUE(summaries.contains("<b>weighted</b> by weight")) << summaries.toStdString();
  // Weights 1 and 3 on identity and a quarter turn: the geodesic mean is 3/4 of it.
  const MethodResult* rv = find_result(test::dataset(*w)->results, "ri-rv");
  ASSERT_NE(rv, nullptr);
  EXPECT_NEAR(rotation_angle(rv->rotation), 0.75 * 1.5707963267948966, 1e-12);

  io::ReadOptions none;
  none.weights_column = "none";
  ASSERT_TRUE(test::open_and_wait(*w, path, none));
  EXPECT_FALSE(test::dataset(*w)->input.set.weighted());
}

// Picks format `id` in the dialog's format chooser; false when it offers none.
bool choose_format(widgets::FormatDialog& dlg, const char* id) {
  for (QComboBox* box : dlg.findChildren<QComboBox*>()) {
    const int k = box->findData(QString(id));
    if (k < 0) continue;
    box->setCurrentIndex(k);
    return true;
  }
  return false;
}

// A file whose format cannot be told (4 columns, no header) opens the format
// dialog, not an error box; choosing the format there loads it.
TEST(FormatDialog, AnAmbiguousFileAsksForItsFormat) {
  const QString path = test::temp_path("four-columns.csv");
  {
    QFile f(path);
    f.open(QIODevice::WriteOnly);
    f.write("1,0,0,0\n0.70710678118654757,0,0,0.70710678118654757\n");
  }
  auto w = test::make_window();
  widgets::FormatDialog* dlg = test::format_dialog_after_open(*w, path, "Give --format");
  ASSERT_NE(dlg, nullptr);
  EXPECT_TRUE(dlg->isVisible());
  EXPECT_TRUE(w->findChildren<QMessageBox*>().isEmpty());  // asked, not failed
  ASSERT_TRUE(choose_format(*dlg, "quat-wxyz"));
  EXPECT_TRUE(dlg->preview_error().isEmpty()) << dlg->preview_error().toStdString();
  QSignalSpy loaded(w.get(), &widgets::MainWindow::dataset_loaded);
  dlg->accept();
  ASSERT_TRUE(loaded.count() > 0 || loaded.wait(60000));
  EXPECT_EQ(test::dataset(*w)->input.set.size(), 2u);
  EXPECT_EQ(test::dataset(*w)->input.format, "quat-wxyz");
}

// yaw, pitch, roll without a sequence: the window asks for the format, as
// `rotavg average` refuses the file naming --format euler-... (both with the
// reader's one message); euler-ZYX in degrees chosen there reads the
// rotations the command reads with those options.
TEST(FormatDialog, EulerColumnsWithoutASequenceAskForTheSequence) {
  const QString path = test::temp_path("yaw-pitch-roll.csv");
  {
    QFile f(path);
    f.open(QIODevice::WriteOnly);
    f.write("yaw,pitch,roll\n10,20,30\n12,18,33\n");
  }
  const test_support::RunResult cli = test::run(ROTAVG_CLI, {"average", path}, 60000);
  EXPECT_EQ(cli.exit_code, 2) << cli.out;
  EXPECT_NE(cli.err.find("--format euler-"), std::string::npos) << cli.err;
  auto w = test::make_window();
  widgets::FormatDialog* dlg = test::format_dialog_after_open(*w, path, "--format euler-");
  ASSERT_NE(dlg, nullptr);
  EXPECT_TRUE(cli.err.find(test::last_load_error().toStdString()) != std::string::npos)
      << "window: " << test::last_load_error().toStdString() << "\ncli: " << cli.err;
  EXPECT_TRUE(w->findChildren<QMessageBox*>().isEmpty());  // asked, not failed
  ASSERT_TRUE(choose_format(*dlg, "euler-ZYX"));
  dlg->findChild<QCheckBox*>("degrees")->setChecked(true);
  QSignalSpy loaded(w.get(), &widgets::MainWindow::dataset_loaded);
  dlg->accept();
  ASSERT_TRUE(loaded.count() > 0 || loaded.wait(60000));
  EXPECT_EQ(test::dataset(*w)->input.format, "euler-ZYX");
  const Quat q = test::dataset(*w)->input.set.rotations[0];
  const io::ReadResult cli_read = [&] {
    io::ReadOptions o;
    o.format = "euler-ZYX";
    o.degrees = true;
    return io::read_rotations(path.toStdString(), o);
  }();
  EXPECT_LT(q.angularDistance(cli_read.set.rotations[0]), 1e-15);
}

// A NumPy file of two quaternions (N x 4): written by hand from the format's
// description (magic, version 1.0, the header dict padded to 64 bytes, data).
QString write_quaternion_npy() {
  const QString path = test::temp_path("quaternions.npy");
  std::string header = "{'descr': '<f8', 'fortran_order': False, 'shape': (2, 4), }";
  header.append((64 - (10 + header.size() + 1) % 64) % 64, ' ').push_back('\n');
  const double xyzw[8] = {0, 0, 0, 1, 0, 0, 0.70710678118654757, 0.70710678118654757};
  QFile f(path);
  f.open(QIODevice::WriteOnly);
  f.write("\x93NUMPY\x01\x00", 8);
  const char len[2] = {char(header.size() & 0xff), char(header.size() >> 8)};
  f.write(len, 2);
  f.write(header.data(), qint64(header.size()));
  f.write(reinterpret_cast<const char*>(xyzw), sizeof xyzw);  // little-endian, as this machine
  return path;
}

// A binary file (an N x 4 NumPy array) asks for its format as a text file
// does; the dialog shows no bytes as lines and its verdict reads the file.
TEST(FormatDialog, ABinaryArrayAsksForItsFormatAndIsReadWhole) {
  const QString path = write_quaternion_npy();
  auto w = test::make_window();
  widgets::FormatDialog* dlg = test::format_dialog_after_open(*w, path, "Give --format");
  ASSERT_NE(dlg, nullptr);
  const QPlainTextEdit* head = dlg->findChild<QPlainTextEdit*>();
  ASSERT_NE(head, nullptr);
  EXPECT_TRUE(head->toPlainText().startsWith("A binary file")) << head->toPlainText().toStdString();
  EXPECT_FALSE(head->toPlainText().contains("NUMPY"));
  ASSERT_TRUE(choose_format(*dlg, "quat-xyzw"));
  EXPECT_TRUE(dlg->preview_error().isEmpty()) << dlg->preview_error().toStdString();
  EXPECT_TRUE(verdict_of(*dlg).contains("The file reads as")) << verdict_of(*dlg).toStdString();
  EXPECT_TRUE(verdict_of(*dlg).contains("2 rotation(s)"));
  QSignalSpy loaded(w.get(), &widgets::MainWindow::dataset_loaded);
  dlg->accept();
  ASSERT_TRUE(loaded.count() > 0 || loaded.wait(60000));
  EXPECT_EQ(test::dataset(*w)->input.set.size(), 2u);
  EXPECT_EQ(test::dataset(*w)->input.format, "npy quat-xyzw");
}

// `rotavg-gui FILE --export-results OUT` writes what `rotavg average --methods
// all,hinge-axis --json` prints (the app computes every method), weights included; a file it cannot
// read exits 2.
TEST(GuiBatch, ExportResultsMatchesTheCommandLine) {
  const QString path = write_weighted_file();
  const QString out = test::temp_path("batch-results.json");
  const test_support::RunResult gui =
      test::run(ROTAVG_GUI_EXE, {path, "--export-results", out}, 120000);
  ASSERT_FALSE(gui.timed_out);
  ASSERT_EQ(gui.exit_code, 0) << gui.err;
  const test_support::RunResult cli =  // the GUI's methods
      test::run(ROTAVG_CLI, {"average", path, "--methods", "all,hinge-axis", "--json"}, 60000);
  ASSERT_FALSE(cli.timed_out);
  QFile f(out);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  nlohmann::json from_gui = nlohmann::json::parse(f.readAll().toStdString());
  nlohmann::json from_cli = nlohmann::json::parse(cli.out);
  EXPECT_EQ(from_gui["input"], from_cli["input"]);
  EXPECT_EQ(from_gui["input"]["weights_column"], "weight");
  ASSERT_EQ(from_gui["methods"].size(), from_cli["methods"].size());
  for (std::size_t i = 0; i < from_gui["methods"].size(); ++i) {
    auto a = from_gui["methods"][i], b = from_cli["methods"][i];
    a.erase("time_ms");  // the only field that may differ run to run
    b.erase("time_ms");
    EXPECT_EQ(a, b) << i;
  }
  const test_support::RunResult bad = test::run(
      ROTAVG_GUI_EXE, {test::temp_path("no-such-file.csv"), "--export-results", out}, 60000);
  ASSERT_FALSE(bad.timed_out);
  EXPECT_EQ(bad.exit_code, 2);
}

}  // namespace
