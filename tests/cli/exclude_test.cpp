// `rotavg average`, `render` and `plot` with --exclude-outliers (the samples
// the outlier flags mark, left out) and --exclude-rows LIST (a hand-picked
// set): the subset averaged, JSON input.selection, the combination with the
// other selection options, and bad usage (exit 2).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "average_json.hpp"
#include "run_rotavg.hpp"

namespace rotavg::cli_test {
namespace {

using nlohmann::json;

// 40 rotations about +z by a few hundredths of a radian, but for the planted
// outliers: 2 rad about +x at rows 5, 17, 30 and 31.
bool planted(int i) { return i == 5 || i == 17 || i == 30 || i == 31; }

std::string planted_file(const TempDir& dir) {
  std::string text = "qw,qx,qy,qz\n";
  for (int i = 0; i < 40; ++i) {
    char row[160];
    if (planted(i)) {
      std::snprintf(row, sizeof row, "%.17g,%.17g,0,0\n", std::cos(1.0), std::sin(1.0));
    } else {
      const double a = 0.3 + 0.002 * ((i * 7) % 13 - 6);
      std::snprintf(row, sizeof row, "%.17g,0,0,%.17g\n", std::cos(a / 2), std::sin(a / 2));
    }
    text += row;
  }
  return dir.write("planted.csv", text);
}

const json& method(const json& doc, const std::string& id) {
  for (const json& m : doc.at("methods"))
    if (m.at("id") == id) return m;
  ADD_FAILURE() << "no " << id;
  static const json none;
  return none;
}

TEST(CliExclude, ExcludeOutliersLeavesOutThePlantedSamples) {
  TempDir dir;
  const std::string file = planted_file(dir);
  const json flagged = average_json({file, "--exclude-outliers"});
  const json by_hand = average_json({file, "--exclude-rows", "5,17,30:32"});
  ASSERT_FALSE(flagged.is_null());
  ASSERT_FALSE(by_hand.is_null());
  EXPECT_EQ(flagged["input"]["count"], 40);
  EXPECT_EQ(flagged["input"]["selected"], 36);
  EXPECT_EQ(flagged["input"]["selection"], "--exclude-outliers");
  EXPECT_EQ(by_hand["input"]["selected"], 36);
  EXPECT_EQ(by_hand["input"]["selection"], "--exclude-rows 5,17,30:32");
  // The L2 means of the whole set are pulled towards x; of the subset, not.
  for (const char* id : {"eu-svd", "ri-rv", "rva"}) {
    const json& a = method(flagged, id);
    const json& b = method(by_hand, id);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(a["rotvec"][k].get<double>(), b["rotvec"][k].get<double>(), 1e-12) << id;
    EXPECT_NEAR(a["rotvec"][0].get<double>(), 0.0, 1e-12) << id;
    EXPECT_NEAR(a["rotvec"][2].get<double>(), 0.3, 0.01) << id;
  }
  const json all = average_json({file});
  EXPECT_GT(std::abs(method(all, "rva")["rotvec"][0].get<double>()), 0.1);
}

TEST(CliExclude, CombinesWithTheOtherSelectionOptions) {
  TempDir dir;
  const std::string file = planted_file(dir);
  // Rows 0:20 hold the outliers 5 and 17; row 3 by hand as well.
  const json doc = average_json({file, "--rows", "0:20", "--exclude-outliers", "--outlier-level",
                                 "0.001", "--exclude-rows", "3"});
  ASSERT_FALSE(doc.is_null());
  EXPECT_EQ(doc["input"]["selected"], 17);
  EXPECT_EQ(doc["input"]["selection"],
            "--rows 0:20 --exclude-rows 3 --exclude-outliers --outlier-level 0.001");
  // --invert-selection keeps rows 20:40, still without the outliers 30 and 31.
  const json inverse =
      average_json({file, "--rows", "0:20", "--invert-selection", "--exclude-outliers"});
  EXPECT_EQ(inverse["input"]["selected"], 18);
  // The table says how the subset was chosen.
  const RunResult table = run_rotavg({"average", file, "--exclude-outliers"});
  EXPECT_EQ(table.exit_code, 0) << table.err;
  EXPECT_NE(table.out.find("36 of 40 samples selected (4 excluded)"), std::string::npos)
      << table.out;
}

TEST(CliExclude, RefusesBadListsLevelsAndEmptySubsets) {
  TempDir dir;
  const std::string file = planted_file(dir);
  const auto refused = [&](const std::vector<std::string>& options, const std::string& says) {
    std::vector<std::string> args = {"average", file};
    args.insert(args.end(), options.begin(), options.end());
    const RunResult r = run_rotavg(args);
    EXPECT_EQ(r.exit_code, 2) << r.out;
    EXPECT_NE(r.err.find(says), std::string::npos) << r.err;
  };
  refused({"--exclude-rows", "3,40"}, "--exclude-rows: row 40 is past the end (the set has 40");
  refused({"--exclude-rows", "7:2"}, "--exclude-rows 7:2: the range 7:2 is empty");
  refused({"--exclude-rows", ""}, "expected rows and ranges like 3,17,20:25");
  refused({"--exclude-outliers", "--outlier-level", "1.5"}, "--outlier-level: must be between");
  refused({"--exclude-rows", "0:"}, "the selection keeps no sample of 40");
}

#ifdef ROTAVG_HAVE_RENDER
// render and plot parse the same options (selection_options.cpp): each takes
// both, and a row past the end is a usage error there too.
TEST(CliExclude, RenderAndPlotTakeTheOptions) {
  TempDir dir;
  const std::string file = planted_file(dir);
  for (const char* command : {"render", "plot"}) {
    const std::string out = (dir.path() / (std::string(command) + ".svg")).string();
    const RunResult r = run_rotavg({command, file, "-o", out, "--size", "320x240",
                                    "--exclude-outliers", "--exclude-rows", "1,2,3"});
    EXPECT_EQ(r.exit_code, 0) << command << ": " << r.err;
    EXPECT_NE(read_file(out).find("<svg"), std::string::npos) << command;
    const RunResult past = run_rotavg({command, file, "-o", out, "--exclude-rows", "99"});
    EXPECT_EQ(past.exit_code, 2) << command;
    EXPECT_NE(past.err.find("row 99 is past the end"), std::string::npos) << past.err;
  }
}
#endif

}  // namespace
}  // namespace rotavg::cli_test
