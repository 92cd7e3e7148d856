// `rotavg average --methods all,hinge-axis`: the fixed-axis fit is an axis with
// no angle in the JSON and the table, every method's axis is compared with it,
// `all` alone leaves it out, and `--expect` checks it; `generate pendulum-full`
// writes the whole capture with its times.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "run_rotavg.hpp"

namespace rotavg::cli_test {
namespace {

using nlohmann::json;

json average_json(const std::vector<std::string>& args) {
  std::vector<std::string> all{"average"};
  all.insert(all.end(), args.begin(), args.end());
  all.push_back("--json");
  const RunResult r = run_rotavg(all);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return json::parse(r.out);
}

TEST(CliHingeAxis, JsonHasAnAxisWithNullAngleAndEveryMethodsAngleToIt) {
  const json doc = average_json({dataset("pendulum.csv"), "--methods", "all,hinge-axis"});
  ASSERT_EQ(doc.at("methods").size(), 9u);
  const json& h = doc.at("methods").back();
  ASSERT_EQ(h.at("id"), "hinge-axis");
  EXPECT_EQ(h.at("status"), "ok");
  for (const char* k : {"angle_rad", "angle_deg", "rotvec", "quat_wxyz", "matrix"})
    EXPECT_TRUE(h.at(k).is_null()) << k;
  const Eigen::Vector3d a(h.at("axis")[0].get<double>(), h.at("axis")[1].get<double>(),
                          h.at("axis")[2].get<double>());
  EXPECT_NEAR(a.norm(), 1.0, 1e-15);
  EXPECT_LT(a.y(), -0.99);  // the rig's hinge, [0.061, -0.993, -0.097]
  EXPECT_TRUE(std::isfinite(h.at("residual_deg").at("rms").get<double>()));
  for (const json& m : doc.at("methods")) {
    const json& d = m.at("angle_to_hinge_axis_deg");
    ASSERT_TRUE(d.is_number()) << m.at("id");
    EXPECT_GE(d.get<double>(), 0.0) << m.at("id");
    EXPECT_LT(d.get<double>(), 0.1) << m.at("id");
  }
  const json plain = average_json({dataset("pendulum.csv")});
  for (const json& m : plain.at("methods")) {
    EXPECT_NE(m.at("id"), "hinge-axis");
    EXPECT_FALSE(m.contains("angle_to_hinge_axis_deg"));
  }
}

TEST(CliHingeAxis, TableShowsTheAxisNoAngleAndAnAngleColumn) {
  const RunResult r =
      run_rotavg({"average", dataset("pendulum.csv"), "--methods", "ri-rv,hinge-axis"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("hinge/deg"), std::string::npos) << r.out;
  std::istringstream lines(r.out);
  std::string line, hinge_row, rv_row;
  while (std::getline(lines, line)) {
    if (line.rfind("hinge-axis ", 0) == 0) hinge_row = line;
    if (line.rfind("ri-rv ", 0) == 0) rv_row = line;
  }
  ASSERT_FALSE(hinge_row.empty()) << r.out;
  EXPECT_NE(hinge_row.find("—          —"), std::string::npos) << hinge_row;
  EXPECT_NE(hinge_row.find("[ 0.06"), std::string::npos) << hinge_row;
  EXPECT_EQ(hinge_row.find("nan"), std::string::npos) << hinge_row;
  // ri-rv's last column: its axis's angle to the hinge axis, a few thousandths of a degree.
  const double to_hinge = std::stod(rv_row.substr(rv_row.find_last_of(' ') + 1));
  EXPECT_GT(to_hinge, 0.0);
  EXPECT_LT(to_hinge, 0.05);
}

TEST(CliHingeAxis, DegenerateInputFailsWithTheReason) {
  TempDir dir;
  const std::string path = dir.write("id.csv", "qw,qx,qy,qz\n1,0,0,0\n1,0,0,0\n");
  const json doc = average_json({path, "--methods", "all,hinge-axis"});
  const json& h = doc.at("methods").back();
  EXPECT_EQ(h.at("status"), "failed");
  EXPECT_TRUE(h.at("axis").is_null());
  EXPECT_NE(h.at("message").get<std::string>().find("do not rotate"), std::string::npos);
  for (const json& m : doc.at("methods")) EXPECT_TRUE(m.at("angle_to_hinge_axis_deg").is_null());
}

TEST(CliHingeAxis, ExpectChecksTheAxis) {
  TempDir dir;
  const RunResult first =
      run_rotavg({"average", dataset("pendulum.csv"), "--methods", "all,hinge-axis", "--json"});
  ASSERT_EQ(first.exit_code, 0) << first.err;
  const std::string expected = dir.write("expected.json", first.out);
  const RunResult same = run_rotavg(
      {"average", dataset("pendulum.csv"), "--methods", "all,hinge-axis", "--expect", expected});
  EXPECT_EQ(same.exit_code, 0) << same.err;
  json moved = json::parse(first.out);
  moved["methods"].back()["axis"] = {1.0, 0.0, 0.0};
  const std::string wrong = dir.write("wrong.json", moved.dump());
  const RunResult differs = run_rotavg(
      {"average", dataset("pendulum.csv"), "--methods", "all,hinge-axis", "--expect", wrong});
  EXPECT_EQ(differs.exit_code, 1) << differs.err;
  EXPECT_NE(differs.err.find("hinge-axis axis"), std::string::npos) << differs.err;
}

TEST(CliGeneratePendulumFull, EveryFrameWithItsTime) {
  TempDir dir;
  const std::string path = (dir.path() / "full.csv").string();
  const RunResult gen = run_rotavg({"generate", "pendulum-full", "-o", path});
  ASSERT_EQ(gen.exit_code, 0) << gen.err;
  std::ifstream in(path);
  std::string line;
  std::size_t rows = 0;
  double last = -1;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.rfind('#', 0) == 0) continue;
    if (!header) {
      EXPECT_EQ(line, "qw,qx,qy,qz,time,label");
      header = true;
      continue;
    }
    const std::size_t label = line.rfind(','), time = line.rfind(',', label - 1);
    const double t = std::stod(line.substr(time + 1, label - time - 1));
    EXPECT_NEAR(t, rows / 500.0, 1e-15) << "row " << rows;
    EXPECT_GT(t, last);
    last = t;
    ++rows;
  }
  EXPECT_EQ(rows, 4000u);
  // Read back: the same 4000 rotations, both halves of the swing, the bundled file's.
  const json doc = average_json({path, "--methods", "ri-rv,hinge-axis"});
  EXPECT_EQ(doc.at("input").at("count"), 4000);
  const json bundled =
      average_json({dataset("pendulum-full.csv"), "--methods", "ri-rv,hinge-axis"});
  EXPECT_EQ(doc.at("methods")[1].at("axis"), bundled.at("methods")[1].at("axis"));
  EXPECT_LT(doc.at("methods")[0].at("angle_deg").get<double>(), 5.0);  // both halves: near 0
}

}  // namespace
}  // namespace rotavg::cli_test
