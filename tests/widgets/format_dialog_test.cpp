// The format dialog's weights chooser: a column named weight is chosen
// without asking, "none" ignores it, any header column can be chosen, and the
// window's results then match `rotavg average --weights` (issue 10).
#include "rotavg/widgets/format_dialog.hpp"

#include <gtest/gtest.h>

#include <QComboBox>
#include <QFile>
#include <QLabel>

#include "gui_test_util.hpp"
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

}  // namespace
