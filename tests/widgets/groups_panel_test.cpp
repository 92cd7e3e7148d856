// The Groups panel in the real window (issue 26): the drill table opened with
// --group-by lists its 144 groups, each with the count and the ri-rv angle
// `rotavg average --group-by ... --json` gives; clicking a group's row shows
// that group's samples in the window, with `--group` in the equivalent
// command; the filter narrows the rows to the keys matching it.
#include "rotavg/widgets/groups_panel.hpp"

#include <gtest/gtest.h>

#include <QApplication>
#include <QFile>
#include <QHeaderView>
#include <QLineEdit>
#include <QSignalSpy>
#include <QSortFilterProxyModel>
#include <QTableView>
#include <QTest>
#include <nlohmann/json.hpp>

#include "gui_test_util.hpp"
#include "rotavg/widgets/data_panel.hpp"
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
  std::size_t compared = 0;  // the groups the drill's NA rows leave empty have no angle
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
      ++compared;
    }
  }
  EXPECT_GT(compared, 100u);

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
