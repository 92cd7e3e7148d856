// One reference method for residuals (issue 10): the highlighted methods row
// sets the data table's residual column, the colour bar's residuals and
// Display > Residual to; choosing there highlights the row.
#include <gtest/gtest.h>

#include <QComboBox>
#include <QTest>

#include "gui_test_util.hpp"

namespace rotavg::test {
namespace {

TEST(ResidualReference, MethodsRowAndDisplayChoiceAreOneChoice) {
  auto w = make_window();
  ASSERT_TRUE(open_and_wait(*w, data_file("case3.csv"))) << last_load_error().toStdString();
  widgets::MethodsPanel* methods = methods_panel(*w);
  auto* residual_to = qobject_cast<QComboBox*>(display_panel(*w)->control("residual_method"));
  ASSERT_NE(residual_to, nullptr);

  methods->set_current("qaa");
  EXPECT_EQ(sample_model(*w)->residual_method(), "qaa");
  EXPECT_EQ(residual_to->currentData().toString().toStdString(), "qaa");
  EXPECT_EQ(view(*w)->scene().options().residual_method, "qaa");

  residual_to->setCurrentIndex(residual_to->findData("rva"));
  EXPECT_EQ(methods->current(), "rva");
  EXPECT_EQ(sample_model(*w)->residual_method(), "rva");
  EXPECT_EQ(view(*w)->scene().options().residual_method, "rva");
}

}  // namespace
}  // namespace rotavg::test
