// `rotavg markers` and marker files read directly by `rotavg average`: the
// bundled capture end to end, cluster choice, fit weights, and bad input
// (exit code 2, the file named, nothing on stdout).
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <sstream>

#include "average_json.hpp"
#include "run_rotavg.hpp"

namespace rotavg::cli_test {
namespace {

TEST(MarkersCommand, WritesRotationsWithTimeAndRms) {
  TempDir dir;
  const std::string out = (dir.path() / "rot.csv").string();
  const RunResult r = run_rotavg({"markers", dataset("pendulum-markers.c3d"), "-o", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("of 4000 frames fitted"), std::string::npos) << r.err;
  const std::string csv = read_file(out);
  EXPECT_NE(csv.find("\ntime,qw,qx,qy,qz,rms_mm\n0,"), std::string::npos);
  // It reads back as a rotation set, time as labels.
  const RunResult a = run_rotavg({"average", out, "--methods", "qaa"});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_NE(a.out.find("4000 rotations, format quat-wxyz"), std::string::npos) << a.out;
}

TEST(MarkersCommand, AverageReadsC3dAndTrcAlike) {
  const RunResult c = run_rotavg({"average", dataset("pendulum-markers.c3d"), "--json"});
  const RunResult t = run_rotavg({"average", dataset("pendulum-markers.trc"), "--json"});
  ASSERT_EQ(c.exit_code, 0) << c.err;
  ASSERT_EQ(t.exit_code, 0) << t.err;
  EXPECT_NE(c.out.find("\"format\": \"markers-c3d\""), std::string::npos) << c.out.substr(0, 300);
  EXPECT_NE(t.out.find("\"format\": \"markers-trc\""), std::string::npos);
}

TEST(MarkersCommand, ClusterReferenceAndFitWeights) {
  TempDir dir;
  const RunResult r = run_rotavg({"markers", dataset("pendulum-markers.trc"), "--markers",
                                  "M1,M3,M5", "--reference", "first", "--weights", "fit"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("--markers M1,M3,M5"), std::string::npos);
  EXPECT_NE(r.out.find("relative to its first complete frame"), std::string::npos);
  EXPECT_NE(r.out.find("time,qw,qx,qy,qz,rms_mm,weight\n0,1,"), std::string::npos);
  EXPECT_NE(r.err.find("dropped"), std::string::npos);  // 3 markers: a gap drops the frame
  const RunResult w = run_rotavg(
      {"average", dataset("pendulum-markers.c3d"), "--weights", "fit", "--methods", "qaa"});
  ASSERT_EQ(w.exit_code, 0) << w.err;
  EXPECT_NE(w.out.find("weighted by column 'fit'"), std::string::npos) << w.out;
}

TEST(MarkersCommand, BadInputIsExitTwo) {
  TempDir dir;
  const std::string two = dir.write("two.csv", "time,A_x,A_y,A_z,B_x,B_y,B_z\n0,1,0,0,0,1,0\n");
  struct Case {
    std::vector<std::string> args;
    std::string message;
  };
  const std::vector<Case> cases = {
      {{"markers", dataset("pendulum-markers.c3d"), "--markers", "M1,M2,X9"}, "no marker 'X9'"},
      {{"markers", dataset("pendulum-markers.c3d"), "--markers", "M1,M2"}, "at least 3 markers"},
      {{"average", dataset("pendulum-markers.c3d"), "--weights", "weight"}, "'fit'"},
      {{"markers", dataset("case1.csv")}, "not a marker file"},
      {{"markers", two}, two + ": a rigid fit needs at least 3 markers, the cluster has 2"},
      {{"markers", dataset("pendulum-markers.c3d"), "--reference", "median"}, "--reference"},
      {{"average",
        dir.write("cut.c3d", read_file(dataset("pendulum-markers.c3d")).substr(0, 1100))},
       "cut.c3d: byte offset 1024: the file ends in frame 1 of 4000"},
  };
  for (const Case& c : cases) {
    const RunResult r = run_rotavg(c.args);
    EXPECT_EQ(r.exit_code, 2) << c.args[1] << " " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
  }
}

// One name for the reference shape in every command (issue 25):
// --marker-reference, with `markers --reference` its old name.
TEST(MarkersCommand, MarkerReferenceIsOneNameEverywhere) {
  const std::string c3d = dataset("pendulum-markers.c3d");
  const RunResult a = run_rotavg({"markers", c3d, "--marker-reference", "first"});
  const RunResult b = run_rotavg({"markers", c3d, "--reference", "first"});
  const RunResult mean = run_rotavg({"markers", c3d});
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(a.out, mean.out);
  EXPECT_NE(a.out.find("relative to its first complete frame"), std::string::npos);
  const RunResult avg =
      run_rotavg({"average", c3d, "--marker-reference", "first", "--methods", "qaa"});
  EXPECT_EQ(avg.exit_code, 0) << avg.err;
  const RunResult help = run_rotavg({"markers", "--help"});
  EXPECT_NE(help.out.find("--marker-reference"), std::string::npos);
}

// A file cut after whole frames reads them, with a warning (issue 25: Optotrak
// writes such files).
TEST(MarkersCommand, ACutFileReadsTheFramesPresent) {
  TempDir dir;
  const RunResult r = run_rotavg(
      {"markers", dir.write("cut.c3d", read_file(dataset("pendulum-markers.c3d")).substr(0, 4944)),
       "-o", "/dev/null"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("the header says 4000 frames, the file holds 49"), std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("49 of 49 frames fitted"), std::string::npos) << r.err;
}

TEST(MarkersCommand, HalfAlongKeepsThePositiveSwing) {
  const RunResult r =
      run_rotavg({"markers", dataset("pendulum-markers.c3d"), "--half-along", "0,-1,0"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("; 2000 in the half along 0,-1,0"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("--half-along 0,-1,0\n# 2000 of 4000 frames kept"), std::string::npos);
  const RunResult bad =
      run_rotavg({"markers", dataset("pendulum-markers.c3d"), "--half-along", "0,0"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("--half-along: expected a non-zero direction"), std::string::npos);
}

TEST(MarkersCommand, GenerateWritesBothFormats) {
  TempDir dir;
  for (const char* ext : {"c3d", "trc"}) {
    const std::string path = (dir.path() / (std::string("p.") + ext)).string();
    const RunResult g = run_rotavg(
        {"generate", "pendulum-markers", "--frames", "200", "--gaps", "0.1", "-o", path});
    ASSERT_EQ(g.exit_code, 0) << g.err;
    const RunResult m = run_rotavg({"markers", path});
    ASSERT_EQ(m.exit_code, 0) << m.err;
    EXPECT_NE(m.err.find("200 of 200 frames fitted"), std::string::npos) << m.err;
  }
}

}  // namespace
}  // namespace rotavg::cli_test

#ifdef ROTAVG_HAVE_RENDER
namespace rotavg::cli_test {
namespace {

// render reads marker files too, and its own --reference (the reference
// figure) lives beside --marker-reference.
TEST(MarkersCommand, RenderDrawsAMarkerFile) {
  TempDir dir;
  const std::string png = (dir.path() / "m.png").string();
  const RunResult r = run_rotavg({"render", dataset("pendulum-markers.trc"), "-o", png, "--size",
                                  "200x150", "--marker-reference", "first"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_GT(read_file(png).size(), 1000u);
}

}  // namespace
}  // namespace rotavg::cli_test
#endif

namespace rotavg::cli_test {
namespace {

double ri_rv_angle_deg(const nlohmann::json& doc) {
  for (const auto& m : doc["methods"])
    if (m["id"] == "ri-rv") return m["angle_deg"].get<double>();
  ADD_FAILURE() << "no ri-rv";
  return 0;
}

// --marker-reference first: the reference frame fits itself exactly. Its
// weight must be no more than the typical frame's, or the weighted mean is that
// frame (0 degrees, called ok) whatever the other 3999 frames say.
TEST(MarkersFitWeights, TheReferenceFrameEarnsNoWeightByFittingItself) {
  const std::string c3d = dataset("pendulum-markers.c3d");
  const nlohmann::json plain =
      average_json({c3d, "--marker-reference", "first", "--methods", "ri-rv"});
  const nlohmann::json fit =
      average_json({c3d, "--marker-reference", "first", "--weights", "fit", "--methods", "ri-rv"});
  const double a = ri_rv_angle_deg(plain), b = ri_rv_angle_deg(fit);
  EXPECT_GT(a, 1.0) << "the capture's mean is far from its first frame";
  EXPECT_NEAR(b, a, 0.5) << "the fit weights moved the mean to the reference frame";
  const RunResult m = run_rotavg({"markers", c3d, "--reference", "first", "--weights", "fit"});
  ASSERT_EQ(m.exit_code, 0) << m.err;
  std::istringstream rows(m.out);
  std::string line;
  std::vector<double> weights;
  while (std::getline(rows, line))
    if (!line.empty() && line[0] != '#' && line[0] != 't')
      weights.push_back(std::stod(line.substr(line.rfind(',') + 1)));
  ASSERT_GT(weights.size(), 100u);
  const double largest = *std::max_element(weights.begin(), weights.end());
  std::vector<double> sorted = weights;
  std::sort(sorted.begin(), sorted.end());
  EXPECT_EQ(largest, sorted[sorted.size() / 2]) << "no frame outweighs the median frame";
  EXPECT_LE(weights.front(), largest);
}

}  // namespace
}  // namespace rotavg::cli_test
