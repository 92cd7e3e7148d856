// The active subset in the real window: Samples > Exclude Flagged Outliers on
// a set with planted outliers gives the core's averages of the subset in the
// methods table, the excluded rows greyed and marked, the points dimmed in
// the view, the equivalent command line the same numbers; Edit > Undo brings
// the old numbers back; Include All; an empty subset is refused; flagged
// samples are crossed in the view.
#include <gtest/gtest.h>

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QLineEdit>
#include <QMessageBox>
#include <QMouseEvent>
#include <QTableWidget>
#include <QTest>
#include <QUndoStack>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>

#include "gui_test_util.hpp"
#include "rotavg/core/angles.hpp"
#include "rotavg/core/confidence.hpp"
#include "rotavg/core/io/read_rotations.hpp"
#include "rotavg/core/outliers.hpp"
#include "rotavg/core/selection.hpp"
#include "rotavg/widgets/active_subset.hpp"
#include "rotavg/widgets/data_panel.hpp"
#include "rotavg/widgets/render_command_line.hpp"
#include "rotavg/widgets/subset_model.hpp"

using namespace rotavg;
using widgets::MethodsPanel;
using widgets::SampleModel;

namespace {

// 40 rotations about +z near 0.3 rad, but rows 5, 17, 30 and 31: 2 rad about +x.
QString planted_file() {
  const QString path = test::temp_path("subset-planted.csv");
  std::ofstream out(path.toStdString());
  out << "qw,qx,qy,qz\n";
  out.precision(17);
  for (int i = 0; i < 40; ++i) {
    if (i == 5 || i == 17 || i == 30 || i == 31) {
      out << std::cos(1.0) << "," << std::sin(1.0) << ",0,0\n";
    } else {
      const double a = 0.3 + 0.002 * ((i * 7) % 13 - 6);
      out << std::cos(a / 2) << ",0,0," << std::sin(a / 2) << "\n";
    }
  }
  return path;
}

QString cell(MethodsPanel& p, const char* id, int column) {
  const auto* it = p.table()->item(MethodsPanel::row_of(id), column);
  return it ? it->text() : QString();
}

// The methods table's angle (rad, as shown) of every method.
std::vector<QString> angles(MethodsPanel& p) {
  std::vector<QString> out;
  for (const MethodInfo& m : method_catalog())
    out.push_back(cell(p, m.id.c_str(), MethodsPanel::AngleRad));
  return out;
}

widgets::ActiveSubset* active_subset(widgets::MainWindow& w) {
  return w.findChild<widgets::ActiveSubset*>("active_subset");
}

// Waits until the averages of the current subset are shown.
bool settled(widgets::MainWindow& w) {
  widgets::ActiveSubset* s = active_subset(w);
  return QTest::qWaitFor(
      [&] {
        const auto& shown = test::view(w)->scene().included();
        const bool same = shown.empty() ? s->model()->all() : shown == s->model()->included();
        return !s->busy() && same;
      },
      20000);
}

void trigger(widgets::MainWindow& w, const char* name) {
  QAction* a = w.findChild<QAction*>(name);
  ASSERT_TRUE(a) << name;
  a->trigger();
}

}  // namespace

TEST(Subset, ExcludeFlaggedOutliersUndoAndIncludeAll) {
  auto w = test::make_window();
  const QString path = planted_file();
  ASSERT_TRUE(test::open_and_wait(*w, path));
  MethodsPanel& panel = *test::methods_panel(*w);
  widgets::ActiveSubset* subset = active_subset(*w);
  ASSERT_TRUE(subset);
  auto* data = w->findChild<widgets::DataPanel*>();
  ASSERT_TRUE(data);
  EXPECT_TRUE(data->subset_summary().startsWith("All 40 samples averaged."))
      << data->subset_summary().toStdString();
  const std::vector<QString> before = angles(panel);
  const QImage frame_before = test::view(*w)->grabFramebuffer();

  trigger(*w, "exclude_flagged");
  ASSERT_TRUE(settled(*w));

  // The core's averages of the samples the flags leave.
  const io::ReadResult input = io::read_rotations(path.toStdString());
  const OutlierFlags flags = flag_outliers(input.set, 0.01);
  ASSERT_EQ(flags.count, 4u);
  SampleSelection sel;
  sel.excluded.assign(flags.flagged.begin(), flags.flagged.end());
  const SelectionResult kept = select_samples(input.set, sel);
  std::vector<std::string> ids;
  for (const MethodInfo& m : method_catalog()) ids.push_back(m.id);
  const std::vector<MethodResult> core = average_all(ids, kept.subset);
  for (const MethodResult& m : core) {
    if (m.status == Status::failed || m.axis_only) continue;
    EXPECT_EQ(cell(panel, m.id.c_str(), MethodsPanel::AngleRad),
              QString::number(axis_angle_from_quat(m.rotation).angle, 'f', 6))
        << m.id;
  }
  EXPECT_NE(angles(panel), before);  // the L2 means moved back to the cluster
  EXPECT_TRUE(data->subset_summary().startsWith("36 of 40 samples averaged (4 excluded)."))
      << data->subset_summary().toStdString();

  // The table: excluded rows greyed and marked; the flags are those of the samples averaged
  // (issue 29), so the rows left out have no score.
  SampleModel* model = test::sample_model(*w);
  for (int row : {5, 17, 30, 31}) {
    EXPECT_EQ(model->index(row, SampleModel::Subset).data().toString(), "excl.") << row;
    EXPECT_EQ(model->index(row, SampleModel::Outlier).data().toString(), "—") << row;
    EXPECT_TRUE(model->index(row, SampleModel::AngleDeg).data(Qt::ForegroundRole).isValid());
  }
  EXPECT_EQ(model->index(0, SampleModel::Subset).data().toString(), "");
  EXPECT_FALSE(model->index(0, SampleModel::Outlier).data().toString().endsWith("!"));
  EXPECT_TRUE(model->index(0, SampleModel::Outlier).data(Qt::DecorationRole).isNull());
  EXPECT_FALSE(model->index(0, SampleModel::AngleDeg).data(Qt::ForegroundRole).isValid());

  // The view draws the subset's averages and the four points dimmed.
  const std::vector<bool>& shown = test::view(*w)->scene().included();
  ASSERT_EQ(shown.size(), 40u);
  EXPECT_EQ(std::count(shown.begin(), shown.end(), false), 4);
  EXPECT_FALSE(shown[5]);
  const QImage frame_after = test::view(*w)->grabFramebuffer();
  ASSERT_EQ(frame_after.size(), frame_before.size());
  EXPECT_NE(frame_after, frame_before);
  test::screenshot("gui-subset.png");
  // Export Figure draws it with rotavg-render given the same subset.
  EXPECT_EQ(widgets::subset_arguments(shown), (QStringList{"--exclude-rows", "5,17,30,31"}));
  widgets::FigureRequest figure;
  figure.selection = widgets::subset_arguments(shown);
  const QStringList argv = widgets::render_arguments("data.csv", "out.png", figure);
  EXPECT_TRUE(argv.join(' ').contains("--exclude-rows 5,17,30,31")) << argv.join(' ').toStdString();

  // The equivalent command line, run: the window's numbers.
  const QString command = data->command();
  EXPECT_EQ(command, "rotavg average " + path + " --exclude-outliers");
  QStringList args = command.split(' ').mid(1);
  const test_support::RunResult cli = test::run(ROTAVG_CLI, args << "--json", 60000);
  ASSERT_FALSE(cli.timed_out);
  ASSERT_EQ(cli.exit_code, 0) << cli.err;
  const nlohmann::json doc = nlohmann::json::parse(cli.out);
  EXPECT_EQ(doc["input"]["selected"], 36);
  for (const nlohmann::json& m : doc["methods"]) {
    if (m["angle_rad"].is_null()) continue;
    EXPECT_EQ(cell(panel, m["id"].get<std::string>().c_str(), MethodsPanel::AngleRad),
              QString::number(m["angle_rad"].get<double>(), 'f', 6))
        << m["id"];
  }

  // Export Results writes the JSON `rotavg average` prints for the subset.
  const QString exported = test::temp_path("subset-results.json");
  test::results_export(*w)->export_to(exported);
  std::ifstream in(exported.toStdString());
  const nlohmann::json gui = nlohmann::json::parse(in);
  EXPECT_EQ(gui["input"]["selected"], 36);
  EXPECT_EQ(gui["input"]["selection"], "--exclude-outliers");
  std::size_t compared = 0;  // the CLI's `all` has no hinge-axis; the window has it too
  for (const nlohmann::json& m : doc["methods"])
    for (const nlohmann::json& g : gui["methods"])
      if (g["id"] == m["id"]) {
        EXPECT_EQ(g["quat_wxyz"], m["quat_wxyz"]) << m["id"];
        ++compared;
      }
  EXPECT_EQ(compared, doc["methods"].size());

  // Edit > Undo: the old numbers; Redo: the subset's again.
  subset->model()->history()->undo();
  ASSERT_TRUE(settled(*w));
  EXPECT_EQ(angles(panel), before);
  EXPECT_TRUE(test::view(*w)->scene().included().empty());
  subset->model()->history()->redo();
  ASSERT_TRUE(settled(*w));
  EXPECT_EQ(subset->model()->count(), 36u);

  // A hand-picked sample more: its row in --exclude-rows.
  test::view(*w);
  w->select_sample(2);
  trigger(*w, "exclude_selected");
  ASSERT_TRUE(settled(*w));
  EXPECT_EQ(subset->model()->count(), 35u);
  EXPECT_EQ(data->command(), "rotavg average " + path + " --exclude-rows 2,5,17,30,31");

  trigger(*w, "include_all");
  ASSERT_TRUE(settled(*w));
  EXPECT_EQ(angles(panel), before);
  EXPECT_TRUE(data->command().endsWith(path));
}

TEST(Subset, AnEmptySubsetIsRefusedWithAMessage) {
  auto w = test::make_window();
  ASSERT_TRUE(test::open_and_wait(*w, planted_file()));
  widgets::ActiveSubset* subset = active_subset(*w);
  ASSERT_TRUE(subset);
  const std::vector<QString> before = angles(*test::methods_panel(*w));
  // Inverting all would leave none: not offered (issue 27).
  EXPECT_FALSE(w->findChild<QAction*>("invert_inclusion")->isEnabled());
  std::vector<std::size_t> every(40);
  for (std::size_t i = 0; i < every.size(); ++i) every[i] = i;
  subset->model()->set_picked(every);
  trigger(*w, "exclude_selected");  // all of them: none left
  ASSERT_TRUE(QTest::qWaitFor([&] { return w->findChild<QMessageBox*>("subset_refused"); }, 5000));
  QMessageBox* box = w->findChild<QMessageBox*>("subset_refused");
  EXPECT_TRUE(box->text().contains(": no sample would be left to average"))
      << box->text().toStdString();
  subset->model()->set_picked({});
  box->close();
  EXPECT_TRUE(subset->model()->all());
  EXPECT_EQ(subset->model()->history()->count(), 0);
  EXPECT_EQ(angles(*test::methods_panel(*w)), before);
  // The plot's brush keeps a range: one call.
  EXPECT_TRUE(subset->model()->exclude_outside({0, 1, 2, 3, 4, 6}));
  ASSERT_TRUE(settled(*w));
  EXPECT_EQ(subset->model()->count(), 6u);
  EXPECT_FALSE(subset->model()->exclude_outside({}));
}

// Shift+Ctrl-drag a box around the planted outliers' point: they are picked
// (the scene's own world-to-display position of each sample says which lie
// inside), marked, and Exclude Selected leaves them out; Escape clears.
TEST(Subset, BoxSelectionPicksTheSamplesInsideAndExcludesThem) {
  auto w = test::make_window();
  ASSERT_TRUE(test::open_and_wait(*w, planted_file()));
  widgets::SceneView* view = test::view(*w);
  widgets::ActiveSubset* subset = active_subset(*w);
  ASSERT_TRUE(subset);
  const auto at = view->display_position(5);  // device pixels, y up
  ASSERT_TRUE(at);
  const double dpr = view->devicePixelRatioF();
  const QPoint centre(int(at->x() / dpr), int((view->height() * dpr - at->y()) / dpr));
  const QPoint a = centre - QPoint(20, 20), b = centre + QPoint(20, 20);
  std::vector<std::size_t> expected;
  for (std::size_t i = 0; i < 40; ++i) {
    const auto p = view->display_position(i);
    const QPoint q(int(p->x() / dpr), int((view->height() * dpr - p->y()) / dpr));
    if (q.x() >= a.x() && q.x() <= b.x() && q.y() >= a.y() && q.y() <= b.y()) expected.push_back(i);
  }
  EXPECT_EQ(expected, (std::vector<std::size_t>{5, 17, 30, 31}));

  const auto mods = Qt::ShiftModifier | Qt::ControlModifier;
  QTest::mousePress(view, Qt::LeftButton, mods, a);
  QMouseEvent move(QEvent::MouseMove, QPointF(b), view->mapToGlobal(QPointF(b)), Qt::NoButton,
                   Qt::LeftButton, mods);
  QApplication::sendEvent(view, &move);
  QTest::mouseRelease(view, Qt::LeftButton, mods, b);
  EXPECT_EQ(subset->model()->picked(), expected);
  EXPECT_EQ(view->marked(), expected);

  trigger(*w, "exclude_selected");
  ASSERT_TRUE(settled(*w));
  EXPECT_EQ(subset->model()->count(), 36u);
  for (std::size_t i : expected) EXPECT_FALSE(subset->model()->included()[i]);

  QTest::keyClick(view, Qt::Key_Escape);
  EXPECT_TRUE(subset->model()->picked().empty());
  EXPECT_TRUE(view->marked().empty());
}

// The confidence regions are computed with the subset's averages, in the
// same job: the table's ri-rv region is the core's for the subset.
TEST(Subset, ConfidenceRegionsAreThoseOfTheSubset) {
  auto w = test::make_window();
  const QString path = planted_file();
  ASSERT_TRUE(test::open_and_wait(*w, path));
  MethodsPanel& panel = *test::methods_panel(*w);
  trigger(*w, "exclude_flagged");
  ASSERT_TRUE(settled(*w));
  auto* regions = panel.findChild<QCheckBox*>("confidence_regions");
  ASSERT_TRUE(regions);
  regions->setChecked(true);
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return !cell(panel, "ri-rv", MethodsPanel::ConfidenceDeg).isEmpty(); }, 20000));
  ASSERT_TRUE(settled(*w));

  const io::ReadResult input = io::read_rotations(path.toStdString());
  const OutlierFlags flags = flag_outliers(input.set, 0.01);
  SampleSelection sel;
  sel.excluded.assign(flags.flagged.begin(), flags.flagged.end());
  const SelectionResult kept = select_samples(input.set, sel);
  std::vector<MethodResult> core = average_all({"ri-rv"}, kept.subset);
  add_confidence(core, kept.subset, ConfidenceOptions{});
  ASSERT_TRUE(core[0].confidence);
  EXPECT_EQ(cell(panel, "ri-rv", MethodsPanel::ConfidenceDeg),
            QString::number(to_degrees(core[0].confidence->semi_axes(0)), 'f', 3));
}

// The paper's test case 4 in the window: File > Open Sample > Pendulum (full
// capture), then Samples > Keep Positive Angles About the Axis (the reference method's by default);
// the averages are those of `rotavg average … --angle-about ri-rv --positive`, the command the data
// panel shows.
TEST(Subset, KeepPositiveAnglesIsThePapersStep) {
  auto w = test::make_window();
  const QString path = test::data_file("pendulum-full.csv");
  ASSERT_TRUE(test::open_and_wait(*w, path));
  ASSERT_TRUE(settled(*w));
  widgets::ActiveSubset* subset = active_subset(*w);
  MethodsPanel& panel = *test::methods_panel(*w);
  ASSERT_EQ(panel.current(), "ri-rv");
  trigger(*w, "keep_positive_angle");
  ASSERT_TRUE(settled(*w));
  const std::size_t n = subset->model()->included().size();
  EXPECT_GT(subset->model()->count(), n / 4);
  EXPECT_LT(subset->model()->count(), n * 3 / 4);
  auto* data = w->findChild<widgets::DataPanel*>();
  ASSERT_NE(data, nullptr);
  const QString command = data->command();
  EXPECT_EQ(command, "rotavg average " + path + " --angle-about ri-rv --positive");
  const test_support::RunResult cli =
      test::run(ROTAVG_CLI, command.split(' ').mid(1) << "--json", 60000);
  ASSERT_FALSE(cli.timed_out);
  ASSERT_EQ(cli.exit_code, 0) << cli.err;
  const nlohmann::json doc = nlohmann::json::parse(cli.out);
  EXPECT_EQ(doc["input"]["selected"], subset->model()->count());
  std::size_t compared = 0;
  for (const nlohmann::json& m : doc["methods"]) {
    if (m["angle_rad"].is_null()) continue;
    EXPECT_EQ(cell(panel, m["id"].get<std::string>().c_str(), MethodsPanel::AngleRad),
              QString::number(m["angle_rad"].get<double>(), 'f', 6))
        << m["id"];
    ++compared;
  }
  EXPECT_GE(compared, 8u);
  // The status line's residuals are to the subset's averages.
  const QString status_before = test::status_text(*w);
  w->select_sample(0);
  const MethodResult* rv = find_result(subset->results(), "ri-rv");
  ASSERT_NE(rv, nullptr);
  const double residual =
      geodesic_distance(rv->rotation, test::dataset(*w)->input.set.rotations[0]);
  EXPECT_TRUE(
      test::status_text(*w).contains(QString("ri-rv %1°").arg(to_degrees(residual), 0, 'f', 3)))
      << test::status_text(*w).toStdString();
  // The negative half is the rest but for angles of exactly 0.
  trigger(*w, "keep_negative_angle");
  ASSERT_TRUE(settled(*w));
  EXPECT_TRUE(data->command().endsWith("--angle-about ri-rv --negative"));
}

// Keep Positive's direction choice (issue 29): the reference method's axis, the hinge axis
// or X,Y,Z (Samples > Angle Direction), each the subset `rotavg average --angle-about
// ID|hinge-axis|X,Y,Z --positive` keeps: the same rows (by their times, from --samples),
// the command the data panel shows. A direction the selection table refuses leaves the
// choice as it was.
TEST(Subset, KeepPositiveAboutEachDirectionIsTheCommands) {
  auto w = test::make_window();
  const QString path = test::data_file("pendulum-full.csv");
  ASSERT_TRUE(test::open_and_wait(*w, path));
  ASSERT_TRUE(settled(*w));
  widgets::ActiveSubset* subset = active_subset(*w);
  auto* data = w->findChild<widgets::DataPanel*>();
  ASSERT_TRUE(subset && data);
  const std::vector<double>& times = test::dataset(*w)->input.set.times;
  ASSERT_FALSE(times.empty());
  struct Choice {
    const char* action;  // null: set_angle_about(about)
    std::string about, flag;
  };
  const std::vector<Choice> choices = {
      {"angle_about_hinge", "", "hinge-axis"},
      {nullptr, "0.06146,-0.99334,-0.09748", "0.06146,-0.99334,-0.09748"},
      {nullptr, "0,0,1", "0,0,1"},
      {"angle_about_reference", "", "ri-rv"}};
  for (const Choice& c : choices) {
    if (c.action)
      trigger(*w, c.action);
    else
      ASSERT_TRUE(subset->set_angle_about(c.about)) << c.about;
    EXPECT_EQ(subset->angle_about(), c.flag);
    trigger(*w, "include_all");
    ASSERT_TRUE(settled(*w));
    trigger(*w, "keep_positive_angle");
    ASSERT_TRUE(settled(*w));
    const QString command = data->command();
    EXPECT_EQ(command, "rotavg average " + path + " --angle-about " +
                           QString::fromStdString(c.flag) + " --positive");
    const QString samples = test::temp_path("keep-positive-samples.csv");
    const test_support::RunResult cli =
        test::run(ROTAVG_CLI, command.split(' ').mid(1) << "--samples" << samples, 60000);
    ASSERT_FALSE(cli.timed_out);
    ASSERT_EQ(cli.exit_code, 0) << cli.err;
    std::vector<double> cli_times, window_times;
    std::ifstream in(samples.toStdString());
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
      const std::size_t a = line.find(','), b = line.find(',', a + 1);
      cli_times.push_back(std::stod(line.substr(a + 1, b - a - 1)));
    }
    const std::vector<bool>& included = subset->model()->included();
    for (std::size_t i = 0; i < included.size(); ++i)
      if (included[i]) window_times.push_back(times[i]);
    EXPECT_GT(window_times.size(), times.size() / 5) << c.flag;
    EXPECT_LT(window_times.size(), times.size()) << c.flag;
    EXPECT_EQ(window_times, cli_times) << c.flag;
  }
  // Refused: not a direction; the choice stays.
  EXPECT_FALSE(subset->set_angle_about("1,2"));
  EXPECT_EQ(subset->angle_about(), "ri-rv");
  QTest::qWait(50);
  for (QMessageBox* box : w->findChildren<QMessageBox*>("subset_refused")) box->close();
}

// Flagged samples are crossed in the view (a shape, not only the table's
// colour), and Display > outliers hides the crosses.
TEST(Subset, FlaggedOutliersAreCrossedInTheViewUntilTheDisplayHidesThem) {
  auto w = test::make_window();
  ASSERT_TRUE(test::open_and_wait(*w, planted_file()));
  auto* view = test::view(*w);
  EXPECT_EQ(view->scene().outliers_crossed(), 4u);
  ASSERT_TRUE(test::frame_after(*w, [&] { view->request_render(); }));
  const render::Rgb crimson{0.80, 0.0, 0.20};  // the crosses' and their legend swatch's
  EXPECT_GT(test::count_color(view->grabFramebuffer(), crimson, 40), 20);
  auto* box = test::display_panel(*w)->findChild<QCheckBox*>("outliers");
  ASSERT_TRUE(box);
  EXPECT_TRUE(box->isChecked());
  ASSERT_TRUE(test::frame_after(*w, [&] { box->setChecked(false); }));
  EXPECT_EQ(view->scene().outliers_crossed(), 0u);
  EXPECT_EQ(test::count_color(view->grabFramebuffer(), crimson, 40), 0);
}
