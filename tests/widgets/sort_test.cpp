// Sortable tables (issue 27): a click on a column's header in the Methods and
// Samples tables sorts the rows by the column's numbers, not its text ("-0.2"
// before "-0.1", "9" before "12"), a second click the other way; the method
// names stay in their frozen column beside their own numbers, and the samples
// keep their identity (a click on a sorted row selects that sample).
#include <gtest/gtest.h>

#include <QHeaderView>
#include <QTableView>
#include <QTableWidget>
#include <QTest>
#include <cmath>
#include <limits>

#include "gui_test_util.hpp"
#include "rotavg/core/angles.hpp"

namespace rotavg::test {
namespace {

// A user's click on the middle of a column's header.
void click_header(QTableView* table, int column) {
  table->scrollTo(table->model()->index(0, column));
  QTest::qWait(50);
  QHeaderView* h = table->horizontalHeader();
  ASSERT_GT(h->sectionSize(column), 0);
  QTest::mouseClick(
      h->viewport(), Qt::LeftButton, {},
      QPoint(h->sectionViewportPosition(column) + h->sectionSize(column) / 2, h->height() / 2));
  QTest::qWait(50);
}

// The column's shown numbers, top to bottom (NaN for "—" or text).
std::vector<double> column_numbers(const QAbstractItemModel& m, int column) {
  std::vector<double> v;
  for (int r = 0; r < m.rowCount(); ++r) {
    bool ok = false;
    const double x = m.index(r, column).data().toString().toDouble(&ok);
    v.push_back(ok ? x : std::numeric_limits<double>::quiet_NaN());
  }
  return v;
}

// Numbers in `ascending` order (or descending), then the cells without one.
::testing::AssertionResult sorted_by_number(const std::vector<double>& v, bool ascending) {
  std::size_t numbers = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (std::isnan(v[i])) continue;
    if (i != numbers)
      return ::testing::AssertionFailure() << "a number after an empty cell, row " << i;
    if (i > 0 && (ascending ? v[i] < v[i - 1] : v[i] > v[i - 1]))
      return ::testing::AssertionFailure() << "row " << i << ": " << v[i] << " after " << v[i - 1];
    ++numbers;
  }
  if (numbers < 3) return ::testing::AssertionFailure() << "only " << numbers << " numbers";
  return ::testing::AssertionSuccess();
}

TEST(Sort, TheMethodsTableSortsByNumberAndKeepsEachMethodsRow) {
  auto w = make_window();
  w->resize(1500, 950);
  w->reset_layout();
  ASSERT_TRUE(open_and_wait(*w, data_file("case2.csv")));
  widgets::MethodsPanel* panel = methods_panel(*w);
  QTableWidget* table = panel->table();
  const std::vector<std::string> shown = panel->shown();
  for (const int column :
       {int(widgets::MethodsPanel::RmsDeg), int(widgets::MethodsPanel::Iterations),
        int(widgets::MethodsPanel::AngleDeg)}) {
    click_header(table, column);
    const bool up = table->horizontalHeader()->sortIndicatorOrder() == Qt::AscendingOrder;
    EXPECT_TRUE(sorted_by_number(column_numbers(*table->model(), column), up)) << column;
    click_header(table, column);  // the other way
    EXPECT_TRUE(sorted_by_number(column_numbers(*table->model(), column), !up)) << column;
  }
  // Each row is still its method's: the name (in the frozen column too) beside its own RMS.
  auto* frozen = table->findChild<QTableView*>("frozen_column");
  ASSERT_NE(frozen, nullptr);
  for (const MethodResult& m : dataset(*w)->results) {
    if (m.status == Status::failed) continue;
    const int r = panel->row_now(m.id);
    ASSERT_GE(r, 0) << m.id;
    EXPECT_EQ(frozen->model()->index(r, 0).data(Qt::UserRole).toString().toStdString(), m.id);
    EXPECT_EQ(table->item(r, widgets::MethodsPanel::RmsDeg)->text(),
              QString::number(m.residual.rms * kDegPerRad, 'f', 3))
        << m.id;
  }
  EXPECT_EQ(panel->shown(), shown) << "sorting changes no method drawn";
  panel->set_current("qaa");
  EXPECT_EQ(panel->current(), "qaa");
}

TEST(Sort, TheSamplesTableSortsByNumberAndAClickSelectsThatSample) {
  auto w = make_window();
  w->resize(1500, 950);
  w->reset_layout();
  ASSERT_TRUE(open_and_wait(*w, data_file("case2.csv")));
  QTableView* table = sample_table(*w);
  widgets::SampleModel* model = sample_model(*w);
  const int column = widgets::SampleModel::PhiX;  // negative and positive: text order differs
  click_header(table, column);
  const bool up = table->horizontalHeader()->sortIndicatorOrder() == Qt::AscendingOrder;
  EXPECT_TRUE(sorted_by_number(column_numbers(*model, column), up));
  click_header(table, column);
  EXPECT_TRUE(sorted_by_number(column_numbers(*model, column), !up));
  // The residual column (one and two digits before the point) likewise.
  click_header(table, widgets::SampleModel::ResidualDeg);
  EXPECT_TRUE(
      sorted_by_number(column_numbers(*model, widgets::SampleModel::ResidualDeg),
                       table->horizontalHeader()->sortIndicatorOrder() == Qt::AscendingOrder));
  // The first row is now some other sample: its "#" says which, and a click selects it.
  const std::size_t sample = model->sample_of(0);
  EXPECT_EQ(model->index(0, widgets::SampleModel::Index).data().toString(),
            QString::number(sample));
  ASSERT_NE(sample, 0u) << "the sort left the first sample first";
  table->scrollToTop();
  QTest::qWait(50);
  const QRect cell = table->visualRect(model->index(0, widgets::SampleModel::AngleDeg));
  QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, cell.center());
  QTest::qWait(50);
  ASSERT_TRUE(view(*w)->selected().has_value());
  EXPECT_EQ(*view(*w)->selected(), sample);
  EXPECT_TRUE(status_text(*w).contains(QString("Sample %1").arg(sample)))
      << status_text(*w).toStdString();
  // Selecting a sample elsewhere (the view) shows its row wherever the sort put it.
  w->select_sample(5);
  const QModelIndex current = table->selectionModel()->currentIndex();
  EXPECT_EQ(current.row(), model->row_of(5));
  EXPECT_EQ(model->index(current.row(), widgets::SampleModel::Index).data().toString(), "5");
}

}  // namespace
}  // namespace rotavg::test
