// `rotavg average --samples OUT.csv` and the outlier flags: the CSV holds each sample's
// label, its residual to every method (checked here against the geodesic angle to the
// method's quaternion in --json) and its outlier score and flag, which agree with the
// JSON's "outliers" block and the table's line; bad usage is exit code 2.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sstream>

#include "rotavg/core/angles.hpp"
#include "run_rotavg.hpp"

namespace rotavg::cli_test {
namespace {

using nlohmann::json;
using Quatd = Eigen::Quaterniond;

// 30 labelled samples within about 3 deg of a rotation, the last two 60 and 120 deg off.
std::string labelled_set(std::vector<Quatd>& samples) {
  std::ostringstream csv;
  csv.precision(17);
  csv << "qw,qx,qy,qz,label\n";
  const Quatd center(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  for (int i = 0; i < 30; ++i) {
    const Eigen::Vector3d axis(std::sin(1.3 * i), std::cos(2.1 * i), std::sin(0.7 * i + 1));
    double angle = 0.05 * std::fmod(0.37 * i, 1.0);
    if (i == 28) angle = kPi / 3;
    if (i == 29) angle = 2 * kPi / 3;
    const Quatd q = center * Quatd(Eigen::AngleAxisd(angle, axis.normalized()));
    samples.push_back(q);
    csv << q.w() << ',' << q.x() << ',' << q.y() << ',' << q.z() << ",frame " << i << "\n";
  }
  return csv.str();
}

std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    std::vector<std::string> fields;
    std::istringstream f(line);
    for (std::string field; std::getline(f, field, ',');) fields.push_back(field);
    if (!line.empty() && line.back() == ',') fields.emplace_back();
    rows.push_back(fields);
  }
  return rows;
}

double geodesic_deg(const Quatd& a, const Quatd& b) {
  const Quatd r = a.conjugate() * b;
  return 2 * std::atan2(r.vec().norm(), std::abs(r.w())) * 180 / kPi;
}

TEST(Samples, CsvHoldsResidualsScoresAndFlagsThatMatchTheJson) {
  TempDir dir;
  std::vector<Quatd> samples;
  const std::string input = dir.write("set.csv", labelled_set(samples));
  const std::string out = (dir.path() / "samples.csv").string();
  const RunResult r = run_rotavg({"average", input, "--json", "--samples", out});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json doc = json::parse(r.out);
  const auto rows = parse_csv(read_file(out));
  ASSERT_EQ(rows.size(), samples.size() + 1);
  const std::vector<std::string>& header = rows[0];
  ASSERT_EQ(header.size(), 2 + doc["methods"].size() + 2);
  EXPECT_EQ(header[0], "sample");
  EXPECT_EQ(header[1], "label");
  EXPECT_EQ(header[header.size() - 2], "outlier_score");
  EXPECT_EQ(header.back(), "outlier");
  for (std::size_t m = 0; m < doc["methods"].size(); ++m) {
    const json& method = doc["methods"][m];
    EXPECT_EQ(header[2 + m], "residual_deg_" + method["id"].get<std::string>());
    ASSERT_EQ(method["status"], "ok") << method["id"];
    const json& q = method["quat_wxyz"];
    const Quatd mean(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(),
                     q[3].get<double>());
    for (std::size_t i = 0; i < samples.size(); ++i)
      EXPECT_NEAR(std::stod(rows[i + 1][2 + m]), geodesic_deg(mean, samples[i]), 1e-9)
          << method["id"] << " sample " << i + 1;
  }
  const json& outliers = doc["outliers"];
  EXPECT_EQ(outliers["method"], "ri-trim");
  EXPECT_EQ(outliers["level"], 0.01);
  EXPECT_EQ(outliers["count"], 2);
  EXPECT_EQ(outliers["flagged"], json({29, 30}));
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const auto& row = rows[i + 1];
    EXPECT_EQ(row[0], std::to_string(i + 1));
    EXPECT_EQ(row[1], "frame " + std::to_string(i));
    const double score = std::stod(row[row.size() - 2]);
    EXPECT_TRUE(std::isfinite(score));
    EXPECT_EQ(row.back(), i >= 28 ? "1" : "0") << i;
    EXPECT_EQ(score > outliers["threshold"].get<double>(), i >= 28) << i;
  }
}

TEST(Samples, TableSaysHowManyAreFlaggedAtTheLevelGiven) {
  TempDir dir;
  std::vector<Quatd> samples;
  const std::string input = dir.write("set.csv", labelled_set(samples));
  const RunResult r = run_rotavg({"average", input, "--outlier-level", "0.001"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("2 samples flagged as outliers (level 0.001"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("samples 29, 30"), std::string::npos) << r.out;
}

// Without ri-trim among the methods the flags cost a method more: only when asked for.
TEST(Samples, FlagsWithoutRiTrimOnlyWhenAsked) {
  TempDir dir;
  std::vector<Quatd> samples;
  const std::string input = dir.write("set.csv", labelled_set(samples));
  const RunResult plain = run_rotavg({"average", input, "--methods", "ri-rv", "--json"});
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  EXPECT_TRUE(json::parse(plain.out).at("outliers").is_null());
  const std::string out = (dir.path() / "s.csv").string();
  const RunResult asked =
      run_rotavg({"average", input, "--methods", "ri-rv", "--json", "--samples", out});
  ASSERT_EQ(asked.exit_code, 0) << asked.err;
  EXPECT_EQ(json::parse(asked.out).at("outliers").at("count"), 2);
  const auto rows = parse_csv(read_file(out));
  ASSERT_EQ(rows[0].size(), 5u);  // sample, label, residual_deg_ri-rv, score, flag
  EXPECT_EQ(rows[0][2], "residual_deg_ri-rv");
  EXPECT_EQ(rows.back().back(), "1");
}

TEST(Samples, BadUsageIsExitCode2AndWritesNothing) {
  TempDir dir;
  std::vector<Quatd> samples;
  const std::string input = dir.write("set.csv", labelled_set(samples));
  for (const char* level : {"0", "1", "-0.1", "1.5", "nan", "x"}) {
    const RunResult r = run_rotavg({"average", input, "--outlier-level", level});
    EXPECT_EQ(r.exit_code, 2) << level << "\n" << r.out;
    EXPECT_NE(r.err.find("outlier-level"), std::string::npos) << r.err;
  }
  const std::string missing = (dir.path() / "no" / "such" / "dir.csv").string();
  for (const std::string& path : {dir.path().string(), missing}) {
    const RunResult r = run_rotavg({"average", input, "--samples", path});
    EXPECT_EQ(r.exit_code, 2) << path << "\n" << r.out;
    EXPECT_NE(r.err.find("--samples"), std::string::npos) << r.err;
    EXPECT_TRUE(r.out.empty()) << r.out;  // refused before any work
  }
  EXPECT_FALSE(std::filesystem::exists(missing));
  const RunResult none = run_rotavg({"average", input, "--samples"});
  EXPECT_EQ(none.exit_code, 2);
}

}  // namespace
}  // namespace rotavg::cli_test

namespace rotavg::cli_test {
namespace {

// Issue 29: the bundled clean captures (a decaying swing, the whole of it, and the marker
// capture fitted to its mean pose) flag nothing at the default family-wise level, and the
// --positive half flags what --exclude-outliers leaves out (the same selection).
TEST(Samples, TheCleanPendulumCapturesFlagNothing) {
  for (const char* name : {"pendulum.csv", "pendulum-full.csv", "pendulum-markers.c3d"}) {
    const RunResult r = run_rotavg({"average", dataset(name), "--json"});
    ASSERT_EQ(r.exit_code, 0) << name << r.err;
    const nlohmann::json doc = nlohmann::json::parse(r.out);
    EXPECT_EQ(doc.at("outliers").at("count"), 0) << name;
    EXPECT_GT(doc.at("outliers").at("threshold").get<double>(), 5.0) << name;  // family-wise
  }
  const std::vector<std::string> half = {
      "average", dataset("pendulum-full.csv"), "--json", "--angle-about", "0,-1,0", "--positive"};
  std::vector<std::string> excluding = half;
  excluding.push_back("--exclude-outliers");
  const nlohmann::json flagged = nlohmann::json::parse(run_rotavg(half).out);
  const nlohmann::json left = nlohmann::json::parse(run_rotavg(excluding).out);
  EXPECT_EQ(
      flagged.at("input").at("selected").get<int>() - left.at("input").at("selected").get<int>(),
      flagged.at("outliers").at("count").get<int>());
}

}  // namespace
}  // namespace rotavg::cli_test
