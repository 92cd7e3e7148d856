// `rotavg average` and `rotavg render` with --rows, --time, --time-column,
// --angle-about with --positive/--negative and --invert-selection: the subset
// averaged (checked by the mean angle of rotations about one axis), the JSON's
// input.selected and input.selection, the table's line, and bad usage (exit 2).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "average_json.hpp"
#include "run_rotavg.hpp"

namespace rotavg::cli_test {
namespace {

using nlohmann::json;

// Ten rotations about +z by (i - 3.5) * 0.1 rad at times 10 + 0.5 i s: rows
// 0-3 turn one way, rows 4-9 the other; the mean of rotations about one axis
// by rva is the mean angle.
double angle(int i) { return (i - 3.5) * 0.1; }

std::string about_z_file(const TempDir& dir, const std::string& time_name = "time") {
  std::string text = time_name + ",qw,qx,qy,qz\n";
  for (int i = 0; i < 10; ++i) {
    char row[160];
    std::snprintf(row, sizeof row, "%.17g,%.17g,0,0,%.17g\n", 10 + 0.5 * i, std::cos(angle(i) / 2),
                  std::sin(angle(i) / 2));
    text += row;
  }
  return dir.write("z.csv", text);
}

double mean_angle(const std::vector<int>& rows) {
  double s = 0;
  for (int i : rows) s += angle(i);
  return s / double(rows.size());
}

// rva's signed angle about +z.
double rva_angle(const json& doc) {
  for (const json& m : doc.at("methods")) {
    if (m.at("id") != "rva") continue;
    return m.at("rotvec")[2].get<double>();
  }
  ADD_FAILURE() << "no rva";
  return NAN;
}

struct Case {
  std::vector<std::string> options;
  std::vector<int> rows;
};

TEST(CliSelection, EachOptionAveragesItsSubset) {
  TempDir dir;
  const std::string file = about_z_file(dir);
  const std::vector<Case> cases = {
      {{"--rows", "2:5"}, {2, 3, 4}},
      {{"--rows", "7:"}, {7, 8, 9}},
      {{"--time", "12:"}, {4, 5, 6, 7, 8, 9}},
      {{"--time", ":11"}, {0, 1, 2}},
      {{"--time", "11:12.5"}, {2, 3, 4, 5}},
      {{"--angle-about", "0,0,1", "--positive"}, {4, 5, 6, 7, 8, 9}},
      {{"--angle-about", "0,0,1", "--negative"}, {0, 1, 2, 3}},
      {{"--angle-about", "0,0,-3", "--positive"}, {0, 1, 2, 3}},
      // ri-rv of rows 4-9 turns +z by 0.3 rad: its axis is +z. (That of all ten, 0.1 rad,
      // is the identity within its interval: refused, TheTableSaysHowManyAreSelected.)
      {{"--rows", "4:", "--angle-about", "ri-rv", "--positive"}, {4, 5, 6, 7, 8, 9}},
      {{"--rows", "2:5", "--invert-selection"}, {0, 1, 5, 6, 7, 8, 9}},
      {{"--rows", "0:8", "--time", "11:", "--angle-about", "0,0,1", "--negative"}, {2, 3}},
  };
  for (const Case& c : cases) {
    std::string given;
    for (const std::string& o : c.options) given += (given.empty() ? "" : " ") + o;
    SCOPED_TRACE(given);
    std::vector<std::string> args{file, "--methods", "rva,ri-rv"};
    args.insert(args.end(), c.options.begin(), c.options.end());
    const json doc = average_json(args);
    if (doc.is_null()) continue;
    EXPECT_EQ(doc.at("input").at("count"), 10);
    EXPECT_EQ(doc.at("input").at("selected"), c.rows.size());
    EXPECT_EQ(doc.at("input").at("selection"), given);
    EXPECT_NEAR(rva_angle(doc), mean_angle(c.rows), 1e-12);
  }
}

TEST(CliSelection, WithoutOptionsEverySampleIsSelected) {
  TempDir dir;
  const json doc = average_json({about_z_file(dir), "--methods", "rva"});
  EXPECT_EQ(doc.at("input").at("count"), 10);
  EXPECT_EQ(doc.at("input").at("selected"), 10);
  EXPECT_EQ(doc.at("input").at("selection"), "all");
}

TEST(CliSelection, TheTableSaysHowManyAreSelected) {
  TempDir dir;
  const std::string file = about_z_file(dir);
  const RunResult r = run_rotavg({"average", file, "--rows", "2:5", "--methods", "rva"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("3 of 10 samples selected (rows 2:5)"), std::string::npos) << r.out;
  const RunResult all = run_rotavg({"average", file, "--methods", "rva"});
  EXPECT_EQ(all.out.find("selected"), std::string::npos) << all.out;
  const RunResult axis = run_rotavg({"average", file, "--rows", "4:", "--angle-about", "ri-rv",
                                     "--positive", "--methods", "rva"});
  EXPECT_NE(axis.out.find("6 of 10 samples selected (rows 4:, positive angle about ["),
            std::string::npos)
      << axis.out;
  EXPECT_NE(axis.out.find(", 1] (the ri-rv average's axis))"), std::string::npos) << axis.out;
  // All ten: ri-rv's 0.1 rad is the identity within its 95% interval; no axis to split by.
  const RunResult noise =
      run_rotavg({"average", file, "--angle-about", "ri-rv", "--negative", "--methods", "rva"});
  EXPECT_EQ(noise.exit_code, 2) << noise.out;
  EXPECT_NE(noise.err.find("its axis is undefined; use hinge-axis"), std::string::npos)
      << noise.err;
}

TEST(CliSelection, TimeColumnByNameAndTheIndexWithout) {
  TempDir dir;
  const std::string file = about_z_file(dir, "stamp");
  // `stamp` is no time column unless named: --time then counts rows.
  const json by_index = average_json({file, "--time", "2:4", "--methods", "rva"});
  EXPECT_EQ(by_index.at("input").at("selected"), 3);
  EXPECT_NEAR(rva_angle(by_index), mean_angle({2, 3, 4}), 1e-12);
  const json named =
      average_json({file, "--time-column", "stamp", "--time", "12:", "--methods", "rva"});
  EXPECT_EQ(named.at("input").at("selected"), 6);
  const json numbered =
      average_json({file, "--time-column", "1", "--time", "12:", "--methods", "rva"});
  EXPECT_EQ(numbered.at("input").at("selected"), 6);
}

TEST(CliSelection, BadUsageExits2WithAMessage) {
  TempDir dir;
  const std::string file = about_z_file(dir);
  const std::string bad_time = dir.write("bad.csv", "time,qw,qx,qy,qz\n0,1,0,0,0\nsoon,1,0,0,0\n");
  const std::vector<std::pair<std::vector<std::string>, std::string>> cases = {
      {{file, "--rows", "5:2"}, "--rows 5:2: the end is before the start"},
      {{file, "--rows", "0:11"}, "--rows 0:11: past the end (the set has 10 samples"},
      {{file, "--rows", "x"}, "--rows x: expected A:B"},
      {{file, "--time", "3:1"}, "--time 3:1: the end is before the start"},
      {{file, "--time", "100:"}, "the selection keeps no sample of 10 (time from 100 s)"},
      {{file, "--positive"}, "--positive: needs --angle-about"},
      {{file, "--angle-about", "0,0,1"}, "give --positive or --negative"},
      {{file, "--angle-about", "0,0,1", "--positive", "--negative"},
       "--positive and --negative: give one of them"},
      {{file, "--angle-about", "up", "--positive"}, "--angle-about up: neither a direction"},
      {{file, "--angle-about", "0,0,0", "--positive"}, "the direction has no length"},
      {{file, "--rows", ""}, "--rows : expected A:B"},
      {{file, "--time-column", "when"}, "--time-column 'when': no such column"},
      {{bad_time}, "bad.csv:3:1: malformed time 'soon' in field 1 (time)"},
  };
  for (const auto& [args, message] : cases) {
    std::vector<std::string> a{"average"};
    a.insert(a.end(), args.begin(), args.end());
    const RunResult r = run_rotavg(a);
    EXPECT_EQ(r.exit_code, 2) << message << "\n" << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

// The paper's test case 4 from the whole capture: the positive half about the
// hinge axis, whose average axis is the simulated hinge's (README). The capture's ri-rv
// average is the identity within its interval (0.0003 deg): --angle-about ri-rv refuses,
// naming hinge-axis, and its JSON axis is null (no axis without a rotation).
TEST(CliSelection, ThePendulumCaptureHalfAboutTheHingeAxis) {
  const json doc = average_json({dataset("pendulum-markers.c3d"), "--angle-about", "hinge-axis",
                                 "--positive", "--methods", "ri-rv"});
  const std::size_t n = doc.at("input").at("count"), k = doc.at("input").at("selected");
  EXPECT_GT(k, n / 3) << k << " of " << n;
  EXPECT_LT(k, 2 * n / 3) << k << " of " << n;
  const json& axis = doc.at("methods")[0].at("axis");
  const double hinge[3] = {0.06137, -0.99338, -0.09713};
  double dot = 0;
  for (int i = 0; i < 3; ++i) dot += axis[i].get<double>() * hinge[i];
  EXPECT_GT(std::abs(dot), std::cos(0.1 * M_PI / 180.0)) << axis;  // within 0.1 degrees

  const RunResult refused = run_rotavg(
      {"average", dataset("pendulum-markers.c3d"), "--angle-about", "ri-rv", "--positive"});
  EXPECT_EQ(refused.exit_code, 2) << refused.err;
  EXPECT_NE(refused.err.find("its axis is undefined; use hinge-axis"), std::string::npos)
      << refused.err;
  const json whole = average_json({dataset("pendulum-markers.c3d"), "--methods", "ri-rv,qaa"});
  for (const json& m : whole.at("methods")) {
    EXPECT_EQ(m.at("status"), "ok") << m;
    EXPECT_TRUE(m.at("axis").is_null()) << m;
    EXPECT_FALSE(m.at("rotvec").is_null()) << m;
    EXPECT_NE(m.at("message").get<std::string>().find("the average is the identity within"),
              std::string::npos)
        << m;
  }
  // Where the angle stands out (the full capture's ri-rv at 1.84 deg) the axis stays.
  const json full = average_json({dataset("pendulum-full.csv"), "--methods", "ri-rv"});
  EXPECT_FALSE(full.at("methods")[0].at("axis").is_null()) << full;
}

#ifdef ROTAVG_HAVE_RENDER
TEST(CliSelection, RenderDrawsTheSubsetAndRefusesBadSelections) {
  TempDir dir;
  const std::string file = about_z_file(dir);
  const std::string png = (dir.path() / "z.png").string();
  const RunResult ok = run_rotavg({"render", file, "-o", png, "--size", "160x120", "--angle-about",
                                   "0,0,1", "--positive", "--methods", "rva"});
  EXPECT_EQ(ok.exit_code, 0) << ok.err;
  EXPECT_FALSE(read_file(png).empty());
  const RunResult bad = run_rotavg({"render", file, "-o", png, "--rows", "9:3"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--rows 9:3: the end is before the start"), std::string::npos) << bad.err;
}
#endif

}  // namespace
}  // namespace rotavg::cli_test
