// The marker chooser (issue 25): opening a real capture with several rigid
// clusters asks which segment to fit; picking the thigh cluster loads the
// averages `rotavg average FILE --markers ...` gives; the choice is
// remembered per file; the Data panel's Markers… opens the chooser again.
#include "rotavg/widgets/marker_chooser.hpp"

#include <gtest/gtest.h>

#include <QComboBox>
#include <QDialogButtonBox>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
#include <QTest>
#include <QTimer>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "gui_test_util.hpp"
#include "rotavg/core/io/read_markers.hpp"
#include "rotavg/core/methods.hpp"
#include "rotavg/widgets/main_window.hpp"
#include "rotavg/widgets/marker_choice.hpp"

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

namespace {

// The window's MarkerChoice (the survey's job).
widgets::MarkerChoice* marker_choice(widgets::MainWindow& w) {
  return w.findChild<widgets::MarkerChoice*>();
}

// `data` as a marker CSV: time, then NAME_x, NAME_y, NAME_z per marker; gaps empty.
QString write_marker_csv(const MarkerTrajectories& data, const QString& name) {
  std::string text = "time";
  for (const std::string& l : data.labels) text += "," + l + "_x," + l + "_y," + l + "_z";
  text += "\n";
  char cell[64];
  for (std::size_t f = 0; f < data.frames; ++f) {
    std::snprintf(cell, sizeof cell, "%.17g", data.time.empty() ? double(f) : data.time[f]);
    text += cell;
    for (std::size_t i = 0; i < data.markers(); ++i) {
      const Vec3 p = data.at(f, i);
      for (int k = 0; k < 3; ++k) {
        if (data.seen(f, i))
          std::snprintf(cell, sizeof cell, ",%.17g", p[k]);
        else
          std::snprintf(cell, sizeof cell, ",");
        text += cell;
      }
    }
    text += "\n";
  }
  const QString path = test::temp_path(name);
  QFile out(path);
  EXPECT_TRUE(out.open(QIODevice::WriteOnly));
  out.write(text.data(), qint64(text.size()));
  return path;
}

}  // namespace

// The file is read and its markers surveyed on a Job: open_file returns at
// once, the event loop runs (a 5 ms timer ticks) until the chooser comes; the
// 277-marker jogging capture is the slowest survey. It is in the shared capture
// folder only (no licence stated for a copy): without it the test is skipped,
// which ctest reports as not run.
TEST(MarkerChooser, TheSurveyRunsOffTheGuiThread) {
  const QString file =
      QStringLiteral(ROTAVG_SHARED_CAPTURE_DIR) + "/opensim_jogging_ViconNexus_277points.c3d";
  if (!QFileInfo::exists(file)) GTEST_SKIP() << "no shared capture " << file.toStdString();
  auto w = test::make_window();
  ASSERT_TRUE(QTest::qWaitForWindowExposed(w.get()));
  QTest::qWait(500);  // the window's first frames drawn: not the survey's concern
  QElapsedTimer clock;
  qint64 last = 0, longest = 0;
  QTimer tick;
  tick.setInterval(5);
  int ticks = 0;
  QObject::connect(&tick, &QTimer::timeout, [&] {
    ++ticks;
    longest = std::max(longest, clock.elapsed() - last);
    last = clock.elapsed();
  });
  clock.start();
  w->open_file(file);
  const qint64 open_ms = clock.elapsed();       // the file's first bytes sniffed, no more
  EXPECT_TRUE(marker_choice(*w)->surveying());  // not done in open_file
  EXPECT_EQ(w->findChild<widgets::MarkerChooser*>(), nullptr);
  EXPECT_TRUE(test::status_text(*w).contains("looking for rigid clusters"))
      << test::status_text(*w).toStdString();
  // Until the survey's outcome arrives (the chooser is then built on the GUI thread).
  qint64 survey_ms = -1;
  QObject::connect(marker_choice(*w), &widgets::MarkerChoice::surveyed, &tick, [&] {
    longest = std::max(longest, clock.elapsed() - last);
    survey_ms = clock.elapsed();
    tick.stop();
  });
  last = clock.elapsed();
  tick.start();
  ASSERT_TRUE(QTest::qWaitFor([&] { return survey_ms >= 0; }, 30000));
  std::printf("open_file %lld ms, survey done at %lld ms, %d ticks, longest gap %lld ms\n",
              static_cast<long long>(open_ms), static_cast<long long>(survey_ms), ticks,
              static_cast<long long>(longest));
  // open_file returned at once: the read and survey of 277 markers (0.1-0.3 s)
  // ran meanwhile, while the event loop turned (each turn repaints the window,
  // which software GL makes slow on a busy machine: the gaps are paints).
  EXPECT_LT(open_ms, 60);
  EXPECT_LT(2 * open_ms, survey_ms);
  widgets::MarkerChooser* c = wait_chooser(*w);
  ASSERT_NE(c, nullptr);
  EXPECT_EQ(c->findChild<QListWidget*>("marker_labels")->count(), 277);
  c->reject();
}

// A survey cancelled, or overtaken by a newer file, opens no chooser.
TEST(MarkerChooser, ACancelledSurveyOpensNoChooser) {
  auto w = test::make_window();
  w->open_file(kFile);
  ASSERT_TRUE(marker_choice(*w)->surveying());
  marker_choice(*w)->cancel();
  ASSERT_TRUE(QTest::qWaitFor([&] { return !marker_choice(*w)->surveying(); }, 30000));
  QTest::qWait(200);
  EXPECT_EQ(w->findChild<widgets::MarkerChooser*>(), nullptr);
  EXPECT_TRUE(test::status_text(*w).contains("Cancelled reading the markers"))
      << test::status_text(*w).toStdString();

  // Opened again and then another file at once: that file loads, no chooser.
  QSignalSpy loaded(w.get(), &widgets::MainWindow::dataset_loaded);
  w->open_file(kFile);
  w->open_file(test::data_file("case1.csv"));
  ASSERT_TRUE(QTest::qWaitFor([&] { return loaded.count() > 0; }, 60000));
  ASSERT_TRUE(QTest::qWaitFor([&] { return !marker_choice(*w)->surveying(); }, 30000));
  QTest::qWait(200);
  EXPECT_EQ(w->findChild<widgets::MarkerChooser*>(), nullptr);
  EXPECT_TRUE(test::dataset(*w)->input.path.find("case1.csv") != std::string::npos);
}

// A marker CSV (the table `--markers` reads) opens the chooser as C3D and TRC do.
TEST(MarkerChooser, AMarkerCsvOpensTheChooser) {
  const MarkerTrajectories data = io::read_markers(kFile.toStdString());
  const QString csv = write_marker_csv(data, "side_cutting_markers.csv");
  EXPECT_TRUE(widgets::MarkerChoice::is_marker_file(csv));
  EXPECT_FALSE(widgets::MarkerChoice::is_marker_file(test::data_file("case1.csv")));
  auto w = test::make_window();
  w->open_file(csv);
  widgets::MarkerChooser* c = wait_chooser(*w);
  ASSERT_NE(c, nullptr) << "no marker chooser on the marker CSV";
  EXPECT_EQ(c->findChild<QListWidget*>("marker_labels")->count(), int(data.markers()));
  const QStringList chosen = click_cluster(*c, "R.TH");
  ASSERT_EQ(chosen.size(), 4);
  load(*w, *c);
  auto set = test::dataset(*w);
  ASSERT_NE(set, nullptr);
  ASSERT_TRUE(set->input.markers.has_value());
  EXPECT_EQ(set->options.markers, chosen.join(",").toStdString());
  EXPECT_EQ(set->input.set.size(), data.frames);
}

// The knee's hinge axis from the window: the shank R.SH relative to the thigh
// R.TH, as `rotavg average --markers R.SH... --relative-to R.TH...` gives it.
TEST(MarkerChooser, RelativeToGivesTheCommandLinesHingeAxis) {
  auto w = test::make_window();
  w->open_file(kFile);
  widgets::MarkerChooser* c = wait_chooser(*w);
  ASSERT_NE(c, nullptr);
  const QStringList thigh = click_cluster(*c, "R.TH");
  const QStringList shank = click_cluster(*c, "R.SH");
  ASSERT_EQ(thigh.size(), 4);
  ASSERT_EQ(shank.size(), 3);
  auto* relative = c->findChild<QComboBox*>("relative_to");
  ASSERT_NE(relative, nullptr);
  const int k = relative->findData(thigh.join(","));
  ASSERT_GE(k, 0) << "the thigh cluster is not offered as Relative to";
  relative->setCurrentIndex(k);
  EXPECT_EQ(checked_labels(*c), shank);  // choosing the parent keeps the child
  load(*w, *c);
  auto set = test::dataset(*w);
  ASSERT_NE(set, nullptr);
  EXPECT_EQ(set->options.relative_to, thigh.join(",").toStdString());
  ASSERT_TRUE(set->input.markers.has_value());
  EXPECT_FALSE(set->input.markers->parent.empty());
  const MethodResult* hinge = find_result(set->results, "hinge-axis");
  ASSERT_NE(hinge, nullptr);
  const std::optional<Vec3> axis = result_axis(*hinge);
  ASSERT_TRUE(axis.has_value()) << hinge->message;

  const test_support::RunResult cli =
      test::run(ROTAVG_CLI,
                {"average", kFile, "--markers", shank.join(","), "--relative-to", thigh.join(","),
                 "--methods", "hinge-axis", "--json"},
                60000);
  ASSERT_EQ(cli.exit_code, 0) << cli.err;
  const nlohmann::json j = nlohmann::json::parse(cli.out);
  const auto& a = j["methods"][0]["axis"];
  ASSERT_TRUE(a.is_array()) << cli.out;
  const Vec3 expected(a[0].get<double>(), a[1].get<double>(), a[2].get<double>());
  // The same line (an axis and its opposite are one hinge) within 1e-9 rad.
  EXPECT_LT(std::acos(std::min(1.0, std::abs(axis->normalized().dot(expected.normalized())))), 1e-9)
      << axis->transpose() << " vs " << expected.transpose();
  // Not the shank's own axis in the lab: the parent changed the answer.
  const test_support::RunResult alone = test::run(
      ROTAVG_CLI,
      {"average", kFile, "--markers", shank.join(","), "--methods", "hinge-axis", "--json"}, 60000);
  ASSERT_EQ(alone.exit_code, 0) << alone.err;
  const nlohmann::json alone_doc = nlohmann::json::parse(alone.out);
  const auto& b = alone_doc["methods"][0]["axis"];
  ASSERT_TRUE(b.is_array());
  const Vec3 lab(b[0].get<double>(), b[1].get<double>(), b[2].get<double>());
  EXPECT_GT(std::acos(std::min(1.0, std::abs(axis->normalized().dot(lab.normalized())))), 1e-3);
}
