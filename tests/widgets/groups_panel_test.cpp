// The Groups panel in the real window (issue 26): the drill table opened with
// --group-by lists its 144 groups, each with the count and the ri-rv angle
// `rotavg average --group-by ... --json` gives; clicking a group's row shows
// that group's samples in the window, with `--group` in the equivalent
// command; the filter narrows the rows to the keys matching it.
#include "rotavg/widgets/groups_panel.hpp"

#include <gtest/gtest.h>

#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QHeaderView>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QTest>
#include <nlohmann/json.hpp>

#include "gui_test_util.hpp"
#include "rotavg/widgets/data_panel.hpp"
#include "rotavg/widgets/format_dialog.hpp"
#include "rotavg/widgets/groups_model.hpp"

using namespace rotavg;

namespace {

const QString kDrill = QStringLiteral(ROTAVG_GROUPS_TABLE);

io::ReadOptions drill_options() {
  io::ReadOptions o;
  o.format = "quat-wxyz";
  o.columns = "Q1,Q2,Q3,Q4";
  o.drop_missing = true;
  o.group_by = "Subject,Joint,Position";
  return o;
}

// The CLI's per-group results of the same table.
nlohmann::json cli_groups() {
  const auto r = test::run(
      ROTAVG_CLI,
      {"average", kDrill, "--format", "quat-wxyz", "--columns", "Q1,Q2,Q3,Q4", "--drop-missing",
       "--group-by", "Subject,Joint,Position", "--methods", "all", "--json"},
      60000);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return nlohmann::json::parse(r.out);
}

std::string key_option(const nlohmann::json& group) {
  return "Subject=" + group["key"]["Subject"].get<std::string>() +
         ",Joint=" + group["key"]["Joint"].get<std::string>() +
         ",Position=" + group["key"]["Position"].get<std::string>();
}

// The panel's source row of the group whose key is `key` (-1 when none).
int row_of(const widgets::GroupsModel& m, const std::string& key) {
  for (int r = 0; r < m.rowCount(); ++r)
    if (m.group_option(r).toStdString() == key) return r;
  return -1;
}

}  // namespace

TEST(GroupsPanel, DrillListsItsGroupsAndOpensTheOneClicked) {
  auto w = test::make_window();
  ASSERT_TRUE(test::open_and_wait(*w, kDrill, drill_options(), 120000))
      << test::last_load_error().toStdString();
  auto* panel = w->findChild<widgets::GroupsPanel*>("groups_dock");
  ASSERT_NE(panel, nullptr);
  EXPECT_TRUE(panel->isVisible());
  const widgets::GroupsModel& model = *panel->model();
  ASSERT_EQ(model.rowCount(), 144);
  // Not every row of the file: the first group, opened with --group.
  const auto first = test::dataset(*w);
  ASSERT_TRUE(first);
  EXPECT_EQ(first->options.group, model.group_option(0).toStdString());
  EXPECT_LT(first->input.set.size(), 20u);

  // Each group's count and ri-rv angle are the CLI's.
  const nlohmann::json doc = cli_groups();
  ASSERT_EQ(doc["groups"].size(), 144u);
  const int angle = model.angle_column("ri-rv");
  ASSERT_GE(angle, 0);
  const int count = model.first_method_column() - 2;
  const int axis = model.method_column("ri-rv", widgets::GroupsModel::axis);
  const int rms = model.method_column("ri-rv", widgets::GroupsModel::rms);
  ASSERT_GT(axis, angle);
  ASSERT_GT(rms, angle);
  std::size_t compared = 0;  // the groups the drill's NA rows leave empty have no angle
  std::size_t axes = 0;
  for (const nlohmann::json& g : doc["groups"]) {
    const int r = row_of(model, key_option(g));
    ASSERT_GE(r, 0) << key_option(g);
    EXPECT_EQ(model.index(r, count).data(Qt::UserRole).toULongLong(),
              g["input"]["count"].get<unsigned long long>())
        << key_option(g);
    for (const nlohmann::json& m : g["methods"]) {
      if (m["id"] != "ri-rv" || !m.contains("angle_deg") || !m["angle_deg"].is_number()) continue;
      EXPECT_NEAR(model.index(r, angle).data(Qt::UserRole).toDouble(), m["angle_deg"].get<double>(),
                  1e-9)
          << key_option(g);
      EXPECT_NEAR(model.index(r, rms).data(Qt::UserRole).toDouble(),
                  m["residual_deg"]["rms"].get<double>(), 1e-9)
          << key_option(g);
      // The axis as the CLI prints it to 4 decimals, or a dash where it is undefined.
      const QString shown = model.index(r, axis).data().toString();
      if (m["axis"].is_array()) {
        ++axes;
        const QString expected = QStringLiteral("[%1, %2, %3]")
                                     .arg(m["axis"][0].get<double>(), 0, 'f', 4)
                                     .arg(m["axis"][1].get<double>(), 0, 'f', 4)
                                     .arg(m["axis"][2].get<double>(), 0, 'f', 4);
        EXPECT_EQ(shown, expected) << key_option(g);
      } else {
        EXPECT_EQ(shown, QStringLiteral("—")) << key_option(g);
      }
      ++compared;
    }
  }
  EXPECT_GT(compared, 100u);
  EXPECT_GT(axes, 0u);
  EXPECT_EQ(model.headerData(rms, Qt::Horizontal).toString(), QStringLiteral("ri-rv RMS (°)"));

  // Sorted by count, the last row clicked: that group alone in the window.
  QTableView* table = panel->table();
  table->sortByColumn(count, Qt::AscendingOrder);
  const QModelIndex last = panel->proxy()->index(panel->proxy()->rowCount() - 1, 0);
  const std::string key = last.data(widgets::GroupsModel::KeyRole).toString().toStdString();
  const nlohmann::json* chosen = nullptr;
  for (const nlohmann::json& g : doc["groups"])
    if (key_option(g) == key) chosen = &g;
  ASSERT_NE(chosen, nullptr) << key;
  table->scrollTo(last);
  QSignalSpy loaded(w.get(), &widgets::MainWindow::dataset_loaded);
  QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, table->visualRect(last).center());
  ASSERT_TRUE(QTest::qWaitFor([&] { return loaded.count() > 0; }, 60000));
  const auto data = test::dataset(*w);
  EXPECT_EQ(data->options.group, key);
  EXPECT_EQ(data->input.set.size(), (*chosen)["input"]["count"].get<std::size_t>());
  const QString command = w->findChild<widgets::DataPanel*>()->command();
  EXPECT_TRUE(command.contains("--group " + QString::fromStdString(key))) << command.toStdString();
  EXPECT_FALSE(command.contains("--group-by")) << command.toStdString();
  test::screenshot("gui-groups.png");

  // The filter: only the keys that match.
  std::size_t subject3 = 0;
  for (const nlohmann::json& g : doc["groups"]) subject3 += g["key"]["Subject"] == "3";
  ASSERT_GT(subject3, 0u);
  QTest::keyClicks(panel->filter(), "Subject=3,");
  EXPECT_EQ(std::size_t(panel->proxy()->rowCount()), subject3);
  for (int r = 0; r < panel->proxy()->rowCount(); ++r)
    EXPECT_TRUE(panel->proxy()
                    ->index(r, 0)
                    .data(widgets::GroupsModel::KeyRole)
                    .toString()
                    .startsWith("Subject=3,"));
}

// A CSV line's cells (a quoted cell may hold commas).
QStringList csv_cells(const QString& line) {
  QStringList cells{QString()};
  bool quoted = false;
  for (const QChar c : line) {
    if (c == '"') quoted = !quoted;
    if (c == ',' && !quoted)
      cells << QString();
    else
      cells.last() += c;
  }
  return cells;
}

// The CSV's rows of cells, without the column `drop` (run times differ).
std::vector<QStringList> csv_rows(const QString& text, const QString& drop) {
  std::vector<QStringList> rows;
  const QStringList lines = text.split('\n', Qt::SkipEmptyParts);
  const int skip = lines.isEmpty() ? -1 : int(csv_cells(lines.first()).indexOf(drop));
  for (const QString& line : lines) {
    QStringList cells = csv_cells(line);
    if (skip >= 0 && skip < cells.size()) cells.removeAt(skip);
    rows.push_back(cells);
  }
  return rows;
}

QString read_text(const QString& path) {
  QFile f(path);
  return f.open(QIODevice::ReadOnly) ? QString::fromUtf8(f.readAll()) : QString();
}

// Export Results, while the groups are shown, writes the per-group table of
// `rotavg average --group-by ... --results-csv`.
TEST(GroupsPanel, ExportResultsWritesThePerGroupTable) {
  auto w = test::make_window();
  ASSERT_TRUE(test::open_and_wait(*w, kDrill, drill_options(), 120000));
  const QString gui = test::temp_path("groups-gui.csv"), cli = test::temp_path("groups-cli.csv");
  test::results_export(*w)->export_to(gui);
  const auto r = test::run(
      ROTAVG_CLI,
      {"average", kDrill, "--format", "quat-wxyz", "--columns", "Q1,Q2,Q3,Q4", "--drop-missing",
       "--group-by", "Subject,Joint,Position", "--methods", "all", "--results-csv", cli},
      60000);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto exported = csv_rows(read_text(gui), "time_ms");
  const auto expected = csv_rows(read_text(cli), "time_ms");
  ASSERT_GT(expected.size(), 144u);
  ASSERT_GT(expected.front().indexOf("angle_deg"), 0);
  ASSERT_EQ(exported.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i)
    EXPECT_EQ(exported[i], expected[i]) << "line " << i + 1;
}

// Without --format the drill table fits more than one: the format dialog
// asks, and keeps the grouping for the load it starts.
TEST(GroupsPanel, AFormatToChooseAsksAndKeepsTheGroups) {
  auto w = test::make_window();
  io::ReadOptions o = drill_options();
  o.format.clear();
  w->open_file(kDrill, o);
  widgets::FormatDialog* dlg = nullptr;
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return (dlg = w->findChild<widgets::FormatDialog*>()) && dlg->isVisible(); }, 60000));
  EXPECT_EQ(dlg->options().group_by, o.group_by);
  dlg->reject();
}

TEST(GroupsPanel, AFileWithoutGroupsHidesIt) {
  auto w = test::make_window();
  ASSERT_TRUE(test::open_and_wait(*w, kDrill, drill_options(), 120000));
  auto* panel = w->findChild<widgets::GroupsPanel*>("groups_dock");
  ASSERT_TRUE(panel->isVisible());
  ASSERT_TRUE(test::open_and_wait(*w, test::data_file("case1.csv")));
  EXPECT_FALSE(panel->isVisible());
  EXPECT_EQ(panel->model()->rowCount(), 0);
}

// The format dialog offers the table's text and integer columns as "group
// by" (not the rotation columns): checking Subject, Joint and Position and
// loading opens the Groups panel with the 144 groups of --group-by.
TEST(GroupsPanel, TheFormatDialogOffersGroupBy) {
  auto w = test::make_window();
  io::ReadOptions o = drill_options();
  o.format.clear();
  o.group_by.clear();
  w->open_file(kDrill, o);
  widgets::FormatDialog* dlg = nullptr;
  ASSERT_TRUE(QTest::qWaitFor(
      [&] { return (dlg = w->findChild<widgets::FormatDialog*>()) && dlg->isVisible(); }, 60000));
  auto* group_by = dlg->findChild<QListWidget*>("group_by");
  ASSERT_NE(group_by, nullptr) << "no group-by choice in the format dialog";
  QStringList offered;
  for (int i = 0; i < group_by->count(); ++i) offered << group_by->item(i)->text();
  EXPECT_EQ(offered, (QStringList{"Subject", "Joint", "Position", "Replicate"}));
  for (int i = 0; i < 3; ++i) group_by->item(i)->setCheckState(Qt::Checked);
  for (QComboBox* c : dlg->findChildren<QComboBox*>())
    if (const int k = c->findData(QStringLiteral("quat-wxyz")); k >= 0) c->setCurrentIndex(k);
  EXPECT_EQ(dlg->options().group_by, "Subject,Joint,Position");
  EXPECT_EQ(dlg->options().format, "quat-wxyz");
  auto* panel = w->findChild<widgets::GroupsPanel*>("groups_dock");
  ASSERT_NE(panel, nullptr);
  QSignalSpy ready(panel, &widgets::GroupsPanel::groups_ready);
  dlg->accept();
  ASSERT_TRUE(QTest::qWaitFor([&] { return ready.count() > 0; }, 120000));
  EXPECT_TRUE(panel->isVisible());
  EXPECT_EQ(panel->model()->rowCount(), 144);
}

// Small multiples: Export figures draws the first groups shown (here the
// filtered Subject=3 rows) one figure each, named by the key as `rotavg
// render --group-by ... -o 'drill-{key}.png'` names them, and each figure is
// the command line's for that group, byte for byte.
TEST(GroupsPanel, ExportFiguresDrawsTheFirstGroupsShown) {
  auto w = test::make_window();
  ASSERT_TRUE(test::open_and_wait(*w, kDrill, drill_options(), 120000));
  auto* panel = w->findChild<widgets::GroupsPanel*>("groups_dock");
  ASSERT_NE(panel, nullptr);
  ASSERT_NE(panel->findChild<QPushButton*>("groups_figures"), nullptr);
  QTest::keyClicks(panel->filter(), "Subject=3,");
  ASSERT_GE(panel->proxy()->rowCount(), 3);
  QStringList keys;  // the first three shown with samples
  for (int r = 0; r < panel->proxy()->rowCount() && keys.size() < 3; ++r) {
    const int g = panel->proxy()->mapToSource(panel->proxy()->index(r, 0)).row();
    if (panel->model()->analysis()->groups[std::size_t(g)].count > 0)
      keys << panel->model()->group_option(g);
  }
  ASSERT_EQ(keys.size(), 3);
  const QString dir = test::temp_path("small-multiples");
  QDir().mkpath(dir);
  QSignalSpy done(panel, &widgets::GroupsPanel::figures_done);
  panel->export_figures(dir + "/drill-{key}.png", 3, QSize(320, 240));
  ASSERT_TRUE(QTest::qWaitFor([&] { return done.count() > 0; }, 180000));
  EXPECT_EQ(done.first().at(0).toInt(), 3);
  const QStringList written = QDir(dir).entryList({"drill-*.png"}, QDir::Files, QDir::Name);
  EXPECT_EQ(written.size(), 3) << written.join(" ").toStdString();
  // Subject=3,Joint=J,Position=P is drill-3_J_P.png.
  QString first = keys.first();
  first.replace(QRegularExpression("[A-Za-z]+="), "").replace(',', '_');
  const QString figure = dir + "/drill-" + first + ".png";
  ASSERT_TRUE(QFileInfo::exists(figure)) << figure.toStdString();
  const QString cli = dir + "/cli.png";
  const auto r =
      test::run(ROTAVG_CLI,
                {"render", kDrill, "--format", "quat-wxyz", "--columns", "Q1,Q2,Q3,Q4",
                 "--drop-missing", "--group", keys.first(), "--size", "320x240", "-o", cli},
                120000);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  QFile a(figure), b(cli);
  ASSERT_TRUE(a.open(QIODevice::ReadOnly) && b.open(QIODevice::ReadOnly));
  EXPECT_TRUE(a.readAll() == b.readAll()) << "the window's figure differs from rotavg render's";
}
