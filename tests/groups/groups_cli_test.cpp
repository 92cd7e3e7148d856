// The command line on tables of many sets: `rotavg average --group-by` (the
// drill set's 144 groups: table, JSON, --results-csv, --expect group by
// group, the dropped rows named on stderr) and `rotavg render --group-by`
// with -o 'out-{key}.png'.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "test_support/read_file.hpp"
#include "test_support/run_program.hpp"
#include "test_support/temp_dir.hpp"

namespace {

using rotavg::test_support::run_program;
using rotavg::test_support::TempDir;

const std::string kDrill = std::string(ROTAVG_TABLES) + "/drill.csv";

std::vector<std::string> drill_args(std::vector<std::string> more) {
  std::vector<std::string> args = {"average",        kDrill,        "--format",
                                   "quat-wxyz",      "--columns",   "Q1,Q2,Q3,Q4",
                                   "--drop-missing", "--group-by",  "Subject,Joint,Position",
                                   "--methods",      "ri-rv,eu-svd"};
  args.insert(args.end(), more.begin(), more.end());
  return args;
}

TEST(GroupsCli, DrillWithoutDropMissingIsRefusedAtItsFirstNA) {
  const auto r = run_program(
      ROTAVG_EXE, {"average", kDrill, "--format", "quat-wxyz", "--columns", "Q1,Q2,Q3,Q4"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("drill.csv:62:9: malformed number 'NA'"), std::string::npos) << r.err;
}

TEST(GroupsCli, DrillGroupsAsJsonCsvAndTable) {
  const TempDir dir;
  const std::string csv = dir.path("out.csv");
  const auto r = run_program(ROTAVG_EXE, drill_args({"--json", "--results-csv", csv}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("dropped 106 rows with a missing cell (--drop-missing), lines 62, 63, 64, "
                       "65, 66, ..."),
            std::string::npos)
      << r.err;
  const nlohmann::json doc = nlohmann::json::parse(r.out);
  EXPECT_EQ(doc["input"]["groups"], 144);
  EXPECT_EQ(doc["input"]["rows"], 720);
  ASSERT_EQ(doc["groups"].size(), 144u);
  EXPECT_EQ(doc["groups"][0]["key"]["Subject"], "1");
  EXPECT_EQ(doc["groups"][0]["methods"].size(), 2u);
  const std::string table = rotavg::test_support::read_file(csv);
  EXPECT_EQ(std::count(table.begin(), table.end(), '\n'), 1 + 144 * 2);

  const auto text = run_program(ROTAVG_EXE, drill_args({}));
  ASSERT_EQ(text.exit_code, 0);
  EXPECT_NE(text.out.find("720 rows, 144 groups by Subject,Joint,Position"), std::string::npos);
  EXPECT_NE(text.out.find("group 144 of 144: Subject=8, Joint=3, Position=6"), std::string::npos)
      << text.out.substr(text.out.size() - 600);

  // --expect against itself, then against a changed group.
  const std::string expected = dir.write("expected.json", r.out);
  EXPECT_EQ(run_program(ROTAVG_EXE, drill_args({"--expect", expected})).exit_code, 0);
  nlohmann::json changed = doc;
  changed["groups"][9]["methods"][1]["quat_wxyz"] = {1.0, 0.0, 0.0, 0.0};
  const auto differ =
      run_program(ROTAVG_EXE, drill_args({"--expect", dir.write("changed.json", changed.dump())}));
  EXPECT_EQ(differ.exit_code, 1);
  EXPECT_NE(differ.err.find("group 10 (Subject=1, Joint=2, Position=4) eu-svd rotation"),
            std::string::npos)
      << differ.err;
}

#ifdef ROTAVG_HAVE_RENDER
TEST(GroupsCli, RenderDrawsOneFigurePerGroup) {
  const TempDir dir;
  const std::string table = dir.write("t.csv",
                                      "site,qw,qx,qy,qz\n"
                                      "a,1,0,0,0\na,0.8,0.6,0,0\n"
                                      "b c,1,0,0,0\nb c,0.6,0,0.8,0\n");
  const auto r = run_program(ROTAVG_EXE, {"render", table, "--group-by", "site", "-o",
                                          dir.path("out-{key}.png"), "--size", "200x150"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(std::filesystem::exists(dir.path("out-a.png")));
  EXPECT_TRUE(std::filesystem::exists(dir.path("out-b-c.png")));
  const auto no_key =
      run_program(ROTAVG_EXE, {"render", table, "--group-by", "site", "-o", dir.path("out.png")});
  EXPECT_EQ(no_key.exit_code, 2);
  EXPECT_NE(no_key.err.find("give {key} in the name"), std::string::npos) << no_key.err;
}
#endif

}  // namespace
