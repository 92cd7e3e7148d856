// The marker chooser (issue 25): opening a real capture with several rigid
// clusters asks which segment to fit; picking the thigh cluster loads the
// averages `rotavg average FILE --markers ...` gives; the choice is
// remembered per file; the Data panel's Markers… opens the chooser again.
#include "rotavg/widgets/marker_chooser.hpp"

#include <gtest/gtest.h>

#include <QDialogButtonBox>
#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "gui_test_util.hpp"
#include "rotavg/core/io/read_markers.hpp"
#include "rotavg/core/methods.hpp"
#include "rotavg/widgets/main_window.hpp"

using namespace rotavg;

namespace {

const QString kFile =
    QStringLiteral(ROTAVG_CAPTURE_DIR) + "/opensim_sideCutting_MotionAnalysisCortex.c3d";

widgets::MarkerChooser* wait_chooser(widgets::MainWindow& w) {
  widgets::MarkerChooser* c = nullptr;
  const bool found = QTest::qWaitFor([&] {
    c = w.findChild<widgets::MarkerChooser*>();
    return c != nullptr && c->isVisible();
  });
  return found ? c : nullptr;
}

QStringList checked_labels(widgets::MarkerChooser& c) {
  auto* list = c.findChild<QListWidget*>("marker_labels");
  QStringList out;
  for (int i = 0; i < list->count(); ++i)
    if (list->item(i)->checkState() == Qt::Checked)
      out << list->item(i)->data(Qt::UserRole).toString();
  return out;
}

// Clicks the found cluster whose text starts with `first`; the labels then checked.
QStringList click_cluster(widgets::MarkerChooser& c, const QString& first) {
  auto* clusters = c.findChild<QListWidget*>("marker_clusters");
  int row = -1;
  for (int i = 0; i < clusters->count(); ++i)
    if (clusters->item(i)->text().startsWith(first)) row = i;
  EXPECT_GE(row, 0) << "no cluster starting with " << first.toStdString();
  if (row < 0) return {};
  clusters->scrollToItem(clusters->item(row));
  QTest::mouseClick(clusters->viewport(), Qt::LeftButton, {},
                    clusters->visualItemRect(clusters->item(row)).center());
  return checked_labels(c);
}

// Clicks Load and waits for the data set's first frame.
void load(widgets::MainWindow& w, widgets::MarkerChooser& c) {
  QSignalSpy frame(&w, &widgets::MainWindow::frame_ready);
  QPushButton* load = c.findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
  EXPECT_TRUE(load->isEnabled());
  QTest::mouseClick(load, Qt::LeftButton);
  EXPECT_TRUE(QTest::qWaitFor([&] { return frame.count() > 0; }, 60000));
}

}  // namespace

TEST(MarkerChooser, ThighClusterLoadsTheCommandLinesAveragesAndIsRemembered) {
  auto w = test::make_window();  // settings cleared: nothing remembered
  QElapsedTimer clock;
  clock.start();
  w->open_file(kFile);
  widgets::MarkerChooser* c = wait_chooser(*w);
  ASSERT_NE(c, nullptr) << "no marker chooser on " << kFile.toStdString();
  const qint64 open_ms = clock.elapsed();
  std::printf("marker chooser open: %lld ms\n", static_cast<long long>(open_ms));
  const MarkerTrajectories data = io::read_markers(kFile.toStdString());
  EXPECT_EQ(c->findChild<QListWidget*>("marker_labels")->count(), int(data.markers()));
  EXPECT_GE(c->findChild<QListWidget*>("marker_clusters")->count(), 2);
  // The filter hides the labels that do not match.
  auto* list = c->findChild<QListWidget*>("marker_labels");
  QTest::keyClicks(c->findChild<QLineEdit*>("marker_filter"), "R.TH");
  int shown = 0;
  for (int i = 0; i < list->count(); ++i) shown += list->item(i)->isHidden() ? 0 : 1;
  EXPECT_EQ(shown, 4);
  EXPECT_TRUE(checked_labels(*c).isEmpty());  // nothing chosen before a pick
  QTest::mouseClick(c->findChild<QLineEdit*>("marker_filter"), Qt::LeftButton);
  QTest::keyClick(c->findChild<QLineEdit*>("marker_filter"), Qt::Key_A, Qt::ControlModifier);
  QTest::keyClick(c->findChild<QLineEdit*>("marker_filter"), Qt::Key_Delete);
  EXPECT_FALSE(list->item(0)->isHidden());

  const QStringList chosen = click_cluster(*c, "R.TH");
  if (const QString dir = qEnvironmentVariable("ROTAVG_SCREENSHOT_DIR"); !dir.isEmpty())
    c->grab().save(dir + "/gui-marker-chooser.png");  // the README's picture
  load(*w, *c);
  EXPECT_EQ(chosen.size(), 4) << chosen.join(",").toStdString();
  for (const QString& l : chosen) EXPECT_TRUE(l.startsWith("R.TH")) << l.toStdString();
  auto data_set = test::dataset(*w);
  ASSERT_NE(data_set, nullptr);
  ASSERT_TRUE(data_set->input.markers.has_value());
  EXPECT_EQ(data_set->options.markers, chosen.join(",").toStdString());

  // The same averages as the command line with that --markers.
  const test_support::RunResult cli =
      test::run(ROTAVG_CLI, {"average", kFile, "--markers", chosen.join(","), "--json"}, 60000);
  ASSERT_EQ(cli.exit_code, 0) << cli.err;
  const nlohmann::json j = nlohmann::json::parse(cli.out);
  int compared = 0;
  for (const auto& m : j["methods"]) {
    if (!m.contains("quat_wxyz")) continue;
    const MethodResult* r = find_result(data_set->results, m["id"].get<std::string>());
    ASSERT_NE(r, nullptr) << m["id"];
    Quat q(m["quat_wxyz"][0].get<double>(), m["quat_wxyz"][1].get<double>(),
           m["quat_wxyz"][2].get<double>(), m["quat_wxyz"][3].get<double>());
    EXPECT_LT(std::abs(std::abs(q.dot(r->rotation)) - 1.0), 1e-12) << m["id"];
    ++compared;
  }
  EXPECT_GE(compared, 3);

  // The Data panel names the cluster and offers Markers…, which reopens the chooser.
  QString summaries;
  for (const QLabel* l : w->findChildren<QLabel*>()) summaries += l->text();
  EXPECT_TRUE(summaries.contains(chosen.join(","))) << summaries.toStdString();
  auto* markers_button = w->findChild<QPushButton*>("markers_button");
  ASSERT_NE(markers_button, nullptr);
  ASSERT_TRUE(markers_button->isVisible());
  QTest::mouseClick(markers_button, Qt::LeftButton);
  widgets::MarkerChooser* again = wait_chooser(*w);
  ASSERT_NE(again, nullptr);
  EXPECT_EQ(checked_labels(*again), chosen);  // it starts from the choice made
  const QStringList shank = click_cluster(*again, "R.SH");
  load(*w, *again);
  EXPECT_EQ(shank.size(), 3) << shank.join(",").toStdString();
  EXPECT_EQ(test::dataset(*w)->options.markers, shank.join(",").toStdString());

  // Reopening the file in a new window: no chooser, the last choice is used.
  w.reset();
  auto w2 = std::make_unique<widgets::MainWindow>();  // settings kept
  w2->show();
  ASSERT_TRUE(test::open_and_wait(*w2, kFile)) << test::last_load_error().toStdString();
  EXPECT_EQ(w2->findChild<widgets::MarkerChooser*>(), nullptr);
  EXPECT_EQ(test::dataset(*w2)->options.markers, shank.join(",").toStdString());
}
