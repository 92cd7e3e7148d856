// The format dialog's variable chooser (issue 13): an .npz and a MAT-file with
// two arrays that could hold the rotations open the dialog with nothing
// chosen and Load disabled; each candidate is listed with its shape and what
// it reads as, vectors are offered as weights by name, and loading the chosen
// one gives the numbers of `rotavg average --variable NAME`.
#include <gtest/gtest.h>
#include <matio.h>

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFile>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <nlohmann/json.hpp>

#include "gui_test_util.hpp"
#include "mat_writer.hpp"
#include "npy_writer.hpp"
#include "rotavg/widgets/format_dialog.hpp"
#include "rotavg/widgets/results_export.hpp"

using namespace rotavg;

namespace {

// Identity and a quarter turn about z, as matrices (C order, Nx3x3) and as
// quaternions w, x, y, z about x: two different data sets in one file.
const std::vector<double> kMatrices{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, -1, 0, 1, 0, 0, 0, 0, 1};
const std::vector<double> kQuaternions{1, 0, 0, 0, 0.70710678118654757, 0.70710678118654757, 0, 0};

QString write_npz() {
  const QString path = test::temp_path("two-candidates.npz");
  const std::string bytes = iotest::zip_bytes({{"A.npy", iotest::npy_bytes({2, 3, 3}, kMatrices)},
                                               {"q.npy", iotest::npy_bytes({2, 4}, kQuaternions)},
                                               {"w.npy", iotest::npy_bytes({2}, {1.0, 3.0})}});
  QFile f(path);
  f.open(QIODevice::WriteOnly);
  f.write(bytes.data(), qint64(bytes.size()));
  return path;
}

QString write_mat() {
  const QString path = test::temp_path("two-candidates.mat");
  // MATLAB's order (3x3xN, first index fastest): R1 the identity twice, R2 both matrices.
  const bool written =
      iotest::write_matrix_mat(path.toStdString(), MAT_FT_MAT5,
                               {{"R1", {1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 0, 0, 1, 0, 0, 0, 1}},
                                {"R2", {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 0, -1, 0, 0, 0, 0, 1}}});
  return written ? path : QString();
}

QPushButton* load_button(widgets::FormatDialog& dlg) {
  return dlg.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
}

// The window's results (as File > Export Results writes them) equal those of
// `rotavg average ARGS --methods all,hinge-axis --json`, but for the times.
void expect_results_as_command_line(widgets::MainWindow& w, QStringList args) {
  const QString out = test::temp_path("variable-results.json");
  w.findChild<widgets::ResultsExport*>()->export_to(out);
  const test_support::RunResult cli = test::run(
      ROTAVG_CLI,
      QStringList{"average"} + args + QStringList{"--methods", "all,hinge-axis", "--json"}, 60000);
  ASSERT_FALSE(cli.timed_out);
  ASSERT_EQ(cli.exit_code, 0) << cli.err;
  QFile f(out);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  nlohmann::json from_gui = nlohmann::json::parse(f.readAll().toStdString());
  nlohmann::json from_cli = nlohmann::json::parse(cli.out);
  EXPECT_EQ(from_gui["input"], from_cli["input"]);
  ASSERT_EQ(from_gui["methods"].size(), from_cli["methods"].size());
  for (std::size_t i = 0; i < from_gui["methods"].size(); ++i) {
    auto a = from_gui["methods"][i], b = from_cli["methods"][i];
    a.erase("time_ms");
    b.erase("time_ms");
    EXPECT_EQ(a, b) << i;
  }
}

TEST(VariableChooser, AnNpzWithTwoCandidatesAsksAndLoadsTheChosenOne) {
  const QString path = write_npz();
  auto w = test::make_window();
  widgets::FormatDialog* dlg =
      test::format_dialog_after_open(*w, path, "choose one with --variable NAME");
  ASSERT_NE(dlg, nullptr);
  EXPECT_TRUE(w->findChildren<QMessageBox*>().isEmpty());  // asked, not failed
  auto* variable = dlg->findChild<QComboBox*>("variable");
  ASSERT_NE(variable, nullptr);
  // Nothing preselected, then the two candidates with shape and meaning; w is no candidate.
  ASSERT_EQ(variable->count(), 3);
  EXPECT_TRUE(variable->currentData().toString().isEmpty());
  EXPECT_EQ(dlg->options().variable, "");
  EXPECT_FALSE(load_button(*dlg)->isEnabled());
  EXPECT_EQ(variable->itemText(1).toStdString(), "A  —  2x3x3, matrices");
  EXPECT_EQ(variable->itemText(2).toStdString(), "q  —  2x4, quaternions or axis-angle");
  test::screenshot("variable-chooser-npz.png");

  // The weights chooser offers the vector by name.
  auto* weights = dlg->findChild<QComboBox*>("weights");
  ASSERT_NE(weights, nullptr);
  const int wk = weights->findData(QString("w"));
  ASSERT_GE(wk, 0);
  EXPECT_TRUE(weights->itemText(wk).contains("2 values")) << weights->itemText(wk).toStdString();

  // Quaternions want their order: chosen in Format, then the preview reads.
  variable->setCurrentIndex(variable->findData(QString("q")));
  EXPECT_TRUE(dlg->preview_error().contains("quat-wxyz, quat-xyzw or axis-angle"))
      << dlg->preview_error().toStdString();
  for (QComboBox* box : dlg->findChildren<QComboBox*>()) {
    if (const int k = box->findData(QString("quat-wxyz")); k >= 0) box->setCurrentIndex(k);
  }
  weights->setCurrentIndex(wk);
  EXPECT_TRUE(dlg->preview_error().isEmpty()) << dlg->preview_error().toStdString();
  EXPECT_TRUE(load_button(*dlg)->isEnabled());
  EXPECT_EQ(dlg->options().variable, "q");
  EXPECT_EQ(dlg->options().weights_column, "w");

  QSignalSpy loaded(w.get(), &widgets::MainWindow::dataset_loaded);
  dlg->accept();
  ASSERT_TRUE(loaded.count() > 0 || loaded.wait(60000));
  EXPECT_EQ(test::dataset(*w)->input.format, "npz quat-wxyz (entry q)");
  EXPECT_EQ(test::dataset(*w)->input.set.weights, (std::vector<double>{1.0, 3.0}));
  expect_results_as_command_line(
      *w, {path, "--variable", "q", "--format", "quat-wxyz", "--weights", "w"});
}

TEST(VariableChooser, AMatFileWithTwoCandidatesLoadsTheChosenOne) {
  const QString path = write_mat();
  ASSERT_FALSE(path.isEmpty());
  auto w = test::make_window();
  widgets::FormatDialog* dlg =
      test::format_dialog_after_open(*w, path, "choose one with --variable NAME");
  ASSERT_NE(dlg, nullptr);
  auto* variable = dlg->findChild<QComboBox*>("variable");
  ASSERT_NE(variable, nullptr);
  ASSERT_EQ(variable->count(), 3);
  EXPECT_TRUE(variable->currentData().toString().isEmpty());
  EXPECT_FALSE(load_button(*dlg)->isEnabled());
  EXPECT_EQ(variable->itemText(2).toStdString(), "R2  —  3x3x2, matrices");
  variable->setCurrentIndex(variable->findData(QString("R2")));
  EXPECT_TRUE(dlg->preview_error().isEmpty()) << dlg->preview_error().toStdString();
  EXPECT_TRUE(load_button(*dlg)->isEnabled());
  QSignalSpy loaded(w.get(), &widgets::MainWindow::dataset_loaded);
  dlg->accept();
  ASSERT_TRUE(loaded.count() > 0 || loaded.wait(60000));
  EXPECT_EQ(test::dataset(*w)->input.format, "mat v5 matrix (variable R2)");
  expect_results_as_command_line(*w, {path, "--variable", "R2"});
}

// `rotavg-gui FILE --variable NAME` reads that variable without asking.
TEST(VariableChooser, TheCommandLineNamesTheVariable) {
  const QString path = write_mat();
  const QString out = test::temp_path("variable-batch.json");
  const test_support::RunResult gui =
      test::run(ROTAVG_GUI_EXE, {path, "--variable", "R1", "--export-results", out}, 120000);
  ASSERT_FALSE(gui.timed_out);
  ASSERT_EQ(gui.exit_code, 0) << gui.err;
  QFile f(out);
  ASSERT_TRUE(f.open(QIODevice::ReadOnly));
  const nlohmann::json j = nlohmann::json::parse(f.readAll().toStdString());
  EXPECT_EQ(j["input"]["format"], "mat v5 matrix (variable R1)") << j["input"].dump();
}

}  // namespace
