// File > Export Samples (issue 27): the table of `rotavg average --samples`
// for the samples the window averages, byte for byte the command's for the
// same request (the whole set, then a subset made with the Samples menu and
// the Delete key); the open data file is never replaced.
#include "rotavg/widgets/samples_export.hpp"

#include <gtest/gtest.h>

#include <QAction>
#include <QFile>
#include <QTableView>
#include <QTest>
#include <cmath>
#include <fstream>

#include "dialog_driver.hpp"
#include "gui_test_util.hpp"
#include "rotavg/widgets/active_subset.hpp"
#include "rotavg/widgets/equivalent_command.hpp"
#include "rotavg/widgets/subset_model.hpp"

namespace rotavg::test {
namespace {

// 30 rotations about +z near 0.4 rad with a label each; rows 4, 11 and 20: 2 rad about +y.
QString labelled_file() {
  const QString path = temp_path("samples-export.csv");
  std::ofstream out(path.toStdString());
  out << "name,qw,qx,qy,qz\n";
  out.precision(17);
  for (int i = 0; i < 30; ++i) {
    out << "s" << i << ",";
    if (i == 4 || i == 11 || i == 20) {
      out << std::cos(1.0) << ",0," << std::sin(1.0) << ",0\n";
    } else {
      const double a = 0.4 + 0.003 * ((i * 5) % 11 - 5);
      out << std::cos(a / 2) << ",0,0," << std::sin(a / 2) << "\n";
    }
  }
  return path;
}

QByteArray contents(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// The window's table through File > Export Samples and its save dialog.
QByteArray exported(widgets::MainWindow& w, const QString& name) {
  const QString path = temp_path(name);
  QFile::remove(path);
  on_modal_dialogs({choose_file(path)});
  action(w, "Export &Samples…")->trigger();
  return contents(path);
}

// `rotavg average` with the window's read and subset options and its methods.
QByteArray command_table(widgets::MainWindow& w, const QString& path, const QString& name) {
  const auto data = dataset(w);
  const auto* subset = w.findChild<widgets::ActiveSubset*>("active_subset");
  QStringList args =
      widgets::average_arguments(path, data->options, subset->model()->command_line_options());
  QStringList ids;
  for (const MethodResult& m : data->results) ids << QString::fromStdString(m.id);
  const QString out = temp_path(name);
  QFile::remove(out);
  args << "--methods" << ids.join(',') << "--samples" << out;
  const test_support::RunResult cli = run(ROTAVG_CLI, args, 60000);
  EXPECT_EQ(cli.exit_code, 0) << args.join(' ').toStdString() << "\n" << cli.err;
  return contents(out);
}

bool settled(widgets::MainWindow& w) {
  const auto* s = w.findChild<widgets::ActiveSubset*>("active_subset");
  return QTest::qWaitFor(
      [&] { return !s->busy() && s->shown_included() == s->model()->included(); }, 20000);
}

TEST(SamplesExport, WritesTheTableOfRotavgAverageSamplesForTheSubset) {
  auto w = make_window();
  const QString path = labelled_file();
  ASSERT_TRUE(open_and_wait(*w, path));
  ASSERT_TRUE(settled(*w));
  const QByteArray whole = exported(*w, "gui-samples-all.csv");
  ASSERT_FALSE(whole.isEmpty());
  EXPECT_TRUE(whole.startsWith("sample,label,residual_deg_")) << whole.left(80).toStdString();
  EXPECT_EQ(whole.count('\n'), 31);
  EXPECT_EQ(whole, command_table(*w, path, "cli-samples-all.csv"));

  // The flagged samples out (Samples menu), then sample 2 (a click on its row, Delete).
  w->findChild<QAction*>("exclude_flagged")->trigger();
  ASSERT_TRUE(settled(*w));
  const auto* subset = w->findChild<widgets::ActiveSubset*>("active_subset");
  const std::size_t kept = subset->model()->count();
  EXPECT_LT(kept, 30u) << "no sample flagged";
  w->activateWindow();  // the Delete shortcut is the window's
  ASSERT_TRUE(QTest::qWaitForWindowActive(w.get()));
  QTableView* table = sample_table(*w);
  const QRect row2 = table->visualRect(sample_model(*w)->index(2, 0));
  QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, row2.center());
  QTest::keyClick(table, Qt::Key_Delete);
  ASSERT_TRUE(settled(*w));
  EXPECT_EQ(subset->model()->count(), kept - 1);
  const QByteArray part = exported(*w, "gui-samples-subset.csv");
  EXPECT_EQ(std::size_t(part.count('\n')), kept);  // the header and kept - 1 samples
  EXPECT_TRUE(part.contains("\n3,s4,") == false) << "sample s4 (flagged) left out";
  EXPECT_EQ(part, command_table(*w, path, "cli-samples-subset.csv"));
  EXPECT_NE(part, whole);
}

TEST(SamplesExport, RefusesToReplaceTheOpenDataFile) {
  auto w = make_window();
  const QString path = labelled_file();
  ASSERT_TRUE(open_and_wait(*w, path));
  ASSERT_TRUE(settled(*w));
  const QByteArray before = contents(path);
  auto* e = w->findChild<widgets::SamplesExport*>("samples_export");
  ASSERT_NE(e, nullptr);
  try {
    e->export_to(path);
    ADD_FAILURE() << "the data file was replaced";
  } catch (const std::exception& x) {
    EXPECT_TRUE(QString(x.what()).contains("the open data file")) << x.what();
  }
  EXPECT_EQ(contents(path), before);
}

}  // namespace
}  // namespace rotavg::test
