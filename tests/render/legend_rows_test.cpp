// The legend's words on their own (legend_rows.hpp): a failed method's row,
// the coinciding averages' notes, the samples left out, thinned and crossed;
// and the scene's data shared, not copied, by a copy (scene_data.hpp).
#include "legend_rows.hpp"

#include <gtest/gtest.h>

#include "number_text.hpp"
#include "outlier_crosses.hpp"
#include "scene_data.hpp"

namespace rotavg::render::detail {
namespace {

MethodResult result(const std::string& id, const Quat& q, Status status = Status::ok) {
  MethodResult r;
  r.id = id;
  r.status = status;
  r.rotation = q;
  return r;
}

std::vector<std::string> texts(const std::vector<LegendEntry>& legend) {
  std::vector<std::string> out;
  for (const LegendEntry& e : legend) out.push_back(e.text);
  return out;
}

TEST(LegendRows, AFailedMethodIsNamedAndNotDrawn) {
  MethodResult failed = result("eu-svd", Quat::Identity(), Status::failed);
  failed.message = "no samples";
  const MethodRows rows = method_rows(
      {"eu-svd", "rva"}, {failed, result("rva", quat_from_rotvec(Vec3(0.5, 0, 0)))}, {});
  ASSERT_EQ(rows.legend.size(), 2u);
  EXPECT_EQ(rows.legend[0].text, "eu-svd (Eq. 4): failed");
  EXPECT_TRUE(rows.legend[0].swatch);
  EXPECT_EQ(rows.legend[1].text, "rva (Eq. 19)");
  ASSERT_EQ(rows.drawn.size(), 1u);
  EXPECT_EQ(rows.drawn[0].id, "rva");
  EXPECT_EQ(rows.drawn[0].layer, 2);  // the failed one keeps its layer
  EXPECT_EQ(rows.results,
            "eu-svd: failed (no samples)\n"
            "rva: 0.5000 rad (28.65 deg) about [1.0000, 0.0000, 0.0000]");
}

TEST(LegendRows, MethodsWithoutAResultHaveNoRow) {
  const MethodRows rows = method_rows({"qaa"}, {result("rva", Quat::Identity())}, {});
  EXPECT_TRUE(rows.legend.empty());
  EXPECT_TRUE(rows.drawn.empty());
  EXPECT_EQ(rows.results, "");
}

TEST(LegendRows, CoincidingAveragesShareTheirLineAndAreNamed) {
  const Quat a = quat_from_rotvec(Vec3(0.32, 0, 0));
  const MethodRows rows = method_rows(
      {"eu-svd", "eu-pd", "rva", "ri-l1"},
      {result("eu-svd", a), result("eu-pd", a), result("rva", quat_from_rotvec(Vec3(0.33, 0, 0))),
       result("ri-l1", quat_from_rotvec(Vec3(0, 0.3, 0)))},
      {});
  const std::vector<std::string> t = texts(rows.legend);
  ASSERT_EQ(t.size(), 6u);
  EXPECT_EQ(t[4], "Axes within 0.5\u00b0, dashed in turn: eu-svd, eu-pd, rva");
  EXPECT_EQ(t[5], "Same average within 0.01\u00b0: eu-svd, eu-pd");
  EXPECT_FALSE(rows.legend[4].swatch);
  // Three dashes in turn on the x axis; ri-l1's line is its own.
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(rows.drawn[i].slot, i);
    EXPECT_EQ(rows.drawn[i].share, 3);
  }
  EXPECT_EQ(rows.drawn[3].share, 1);
}

TEST(LegendRows, AllOnOneAxisSaysAll) {
  const Quat a = quat_from_rotvec(Vec3(0, 0, 1));
  const MethodRows rows = method_rows(
      {"eu-svd", "eu-pd", "rva"},
      {result("eu-svd", a), result("eu-pd", a), result("rva", quat_from_rotvec(Vec3(0, 0, 1.2)))},
      {});
  EXPECT_EQ(rows.legend.back().text, "Same average within 0.01\u00b0: eu-svd, eu-pd");
  EXPECT_EQ(rows.legend[rows.legend.size() - 2].text,
            "Axes within 0.5\u00b0, dashed in turn: all 3");
}

TEST(LegendRows, SamplesLeftOutAreCounted) {
  const MethodRows rows =
      method_rows({"rva"}, {result("rva", Quat::Identity())}, {true, false, true});
  ASSERT_EQ(rows.legend.size(), 2u);
  EXPECT_EQ(rows.legend[1].text, "2 of 3 samples averaged; grey: the 1 left out");
  EXPECT_TRUE(rows.legend[1].swatch);
}

TEST(LegendRows, OutliersAreCountedAndTheirTestNoted) {
  const Rgb c = outlier_color();
  std::vector<LegendEntry> rows = outlier_rows(7, 7, "a test");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].text, "7 outliers, crossed");
  EXPECT_TRUE(rows[0].swatch);
  EXPECT_EQ(rows[0].color.r, c.r);
  EXPECT_EQ(rows[1].text, "Outliers: a test");
  EXPECT_FALSE(rows[1].swatch);
  EXPECT_EQ(outlier_rows(1, 1, "t")[0].text, "1 outlier, crossed");
  EXPECT_EQ(outlier_rows(12000, 1000, "t")[0].text, "12000 outliers, 1000 crossed");

  OutlierFlags flags;
  flags.method = "ri-trim";
  flags.threshold = 3.3682;
  flags.level = 0.01;
  EXPECT_EQ(outlier_test(flags), "Mahalanobis distance at ri-trim > 3.37, set level 0.01");
}

TEST(LegendRows, AThinnedCloudSaysHowMuchIsDrawn) {
  const LegendEntry note = thinning_note(21, 2000, 96);
  EXPECT_EQ(note.text, "Every 21st of the 2000 samples drawn (96); the averages are of all");
  EXPECT_FALSE(note.swatch);
}

TEST(NumberText, OrdinalsFixedAndSignificant) {
  EXPECT_EQ(ordinal(1), "1st");
  EXPECT_EQ(ordinal(2), "2nd");
  EXPECT_EQ(ordinal(3), "3rd");
  EXPECT_EQ(ordinal(4), "4th");
  EXPECT_EQ(ordinal(11), "11th");
  EXPECT_EQ(ordinal(12), "12th");
  EXPECT_EQ(ordinal(13), "13th");
  EXPECT_EQ(ordinal(21), "21st");
  EXPECT_EQ(ordinal(112), "112th");
  EXPECT_EQ(fixed(0.5, 2), "0.50");
  EXPECT_EQ(significant(4.5321, 2), "4.5");
  EXPECT_EQ(significant(0.01234, 2), "0.012");
}

TEST(SceneData, ACopySharesThePointData) {
  SceneData data;
  data.phi = std::make_shared<std::vector<Vec3>>(std::vector<Vec3>{Vec3(0.1, 0, 0)});
  data.cloud_geometry = make_cloud_geometry(*data.phi);
  data.included = {true};
  const SceneData copy = data;
  EXPECT_EQ(copy.phi.get(), data.phi.get());
  EXPECT_EQ(copy.set.get(), data.set.get());
  EXPECT_EQ(copy.results.get(), data.results.get());
  EXPECT_EQ(copy.cloud_geometry.Get(), data.cloud_geometry.Get());
  EXPECT_EQ(copy.included, data.included);
  EXPECT_EQ(copy.pending_view, data.pending_view);
}

}  // namespace
}  // namespace rotavg::render::detail
