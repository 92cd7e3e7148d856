// `rotavg average --json`: the shape the issue specifies, rotations that are what they claim
// (unit axis and quaternion, orthonormal matrix, all consistent with the rotation vector),
// and the paper's Tables 1 and 2 to their printed decimals.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>

#include "rotavg/core/angles.hpp"
#include "run_rotavg.hpp"

namespace rotavg::cli_test {
namespace {

using nlohmann::json;

const std::set<std::string> kStatuses = {"ok", "failed", "not-converged"};

json average_json(const std::vector<std::string>& extra) {
  std::vector<std::string> args{"average"};
  args.insert(args.end(), extra.begin(), extra.end());
  args.push_back("--json");
  const RunResult r = run_rotavg(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return json::parse(r.out);  // throws (test fails) if stdout is not exactly one JSON document
}

const json& method(const json& doc, const std::string& id) {
  for (const json& m : doc.at("methods"))
    if (m.at("id") == id) return m;
  throw std::runtime_error("no method " + id);
}

// Rows that hold numbers: not blank, not a comment, not the header.
std::size_t data_rows(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::size_t n = 0;
  while (std::getline(in, line))
    if (!line.empty() && (std::isdigit(static_cast<unsigned char>(line[0])) || line[0] == '-')) ++n;
  return n;
}

Eigen::Vector3d vec3(const json& a) {
  EXPECT_TRUE(a.is_array() && a.size() == 3) << a;
  return {a.at(0).get<double>(), a.at(1).get<double>(), a.at(2).get<double>()};
}

// Every key of the issue's shape, with its type; the rotation is checked against itself.
void check_method_shape(const json& m) {
  SCOPED_TRACE(m.dump());
  ASSERT_TRUE(m.at("id").is_string());
  ASSERT_TRUE(m.at("status").is_string());
  EXPECT_EQ(kStatuses.count(m.at("status").get<std::string>()), 1u);
  EXPECT_TRUE(m.at("message").is_string());
  EXPECT_TRUE(m.at("iterations").is_number_integer());
  EXPECT_GE(m.at("iterations").get<long>(), 0);
  EXPECT_TRUE(m.at("time_ms").is_number());
  EXPECT_GE(m.at("time_ms").get<double>(), 0.0);
  for (const char* k : {"angle_rad", "axis", "rotvec", "quat_wxyz", "matrix", "residual_deg"})
    ASSERT_TRUE(m.contains(k)) << k;
  const json& res = m.at("residual_deg");

  if (m.at("status") == "failed") {
    // A failed method dresses no number as a result.
    for (const char* k : {"angle_rad", "axis", "rotvec", "quat_wxyz", "matrix"})
      EXPECT_TRUE(m.at(k).is_null()) << k;
    // README: null residual fields; either "residual_deg": null or an object of nulls.
    if (!res.is_null()) {
      for (const char* k : {"rms", "median", "max"}) EXPECT_TRUE(res.at(k).is_null()) << k;
    }
    EXPECT_FALSE(m.at("message").get<std::string>().empty());
    return;
  }
  const double angle = m.at("angle_rad").get<double>();
  EXPECT_GE(angle, 0.0);
  EXPECT_LE(angle, kPi + 1e-12);
  const Eigen::Vector3d axis = vec3(m.at("axis"));
  const Eigen::Vector3d rotvec = vec3(m.at("rotvec"));
  EXPECT_NEAR(axis.norm(), 1.0, 1e-12);
  EXPECT_NEAR(rotvec.norm(), angle, 1e-12);
  if (angle > 1e-9) {
    EXPECT_LE((rotvec - angle * axis).norm(), 1e-12);
  }

  const json& q = m.at("quat_wxyz");
  ASSERT_TRUE(q.is_array() && q.size() == 4);
  const Eigen::Quaterniond quat(q[0].get<double>(), q[1].get<double>(), q[2].get<double>(),
                                q[3].get<double>());
  EXPECT_NEAR(quat.norm(), 1.0, 1e-12);

  const json& mat = m.at("matrix");
  ASSERT_TRUE(mat.is_array() && mat.size() == 3);
  Eigen::Matrix3d R;
  for (int i = 0; i < 3; ++i) R.row(i) = vec3(mat.at(i)).transpose();
  EXPECT_LE((R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NEAR(R.determinant(), 1.0, 1e-12);
  // R = exp([rotvec]x) (Eq. 17), by Eigen's Rodrigues formula, not the code under test.
  const Eigen::Matrix3d from_rotvec =
      angle > 0 ? Eigen::AngleAxisd(angle, rotvec / angle).toRotationMatrix()
                : Eigen::Matrix3d::Identity();
  EXPECT_LE((R - from_rotvec).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_LE((R - quat.normalized().toRotationMatrix()).cwiseAbs().maxCoeff(), 1e-12);

  for (const char* k : {"rms", "median", "max"}) ASSERT_TRUE(res.contains(k)) << k;
  const double rms = res.at("rms").get<double>(), med = res.at("median").get<double>(),
               max = res.at("max").get<double>();
  EXPECT_GE(med, 0.0);
  EXPECT_LE(med, max + 1e-12);
  EXPECT_LE(rms, max + 1e-12);
  EXPECT_LE(max, 180.0 + 1e-9);
}

class CliJsonDataset : public ::testing::TestWithParam<const char*> {};

TEST_P(CliJsonDataset, HasTheIssueShapeAndConsistentRotations) {
  const std::string path = dataset(std::string(GetParam()) + ".csv");
  const json doc = average_json({path});
  const json& input = doc.at("input");
  EXPECT_EQ(input.at("path"), path);
  EXPECT_EQ(input.at("format"), "quat-wxyz");
  EXPECT_EQ(input.at("count").get<std::size_t>(), data_rows(path));
  EXPECT_EQ(input.at("weighted"), false);
  ASSERT_TRUE(doc.at("methods").is_array());
  std::set<std::string> ids;
  for (const json& m : doc.at("methods")) {
    check_method_shape(m);
    ids.insert(m.at("id").get<std::string>());
  }
  EXPECT_EQ(ids, (std::set<std::string>{"eu-svd", "eu-pd", "ri-m", "ri-rv", "qaa", "rva", "ri-l1",
                                        "ri-trim"}));
  EXPECT_EQ(doc.at("methods").size(), 8u);
}

INSTANTIATE_TEST_SUITE_P(Bundled, CliJsonDataset,
                         ::testing::Values("case1", "case2", "case3", "pendulum"));

// To the paper's printed decimals: |value - printed| <= half a unit in the last place.
void expect_printed(const json& m, double angle, const Eigen::Vector3d& axis) {
  SCOPED_TRACE(m.at("id").get<std::string>());
  ASSERT_EQ(m.at("status"), "ok") << m.at("message");
  EXPECT_NEAR(m.at("angle_rad").get<double>(), angle, 0.5e-4 + 1e-12);
  const Eigen::Vector3d got = vec3(m.at("axis"));
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], axis[i], 0.5e-4 + 1e-12) << i;
}

TEST(CliJsonPaper, Table2TestCase3) {
  const json doc = average_json({dataset("case3.csv")});
  expect_printed(method(doc, "eu-svd"), 1.0065, {0.5774, 0.8165, 0});
  expect_printed(method(doc, "eu-pd"), 1.0065, {0.5774, 0.8165, 0});
  expect_printed(method(doc, "ri-rv"), 1.4556, {0.3567, 0.5045, 0.7863});
  expect_printed(method(doc, "qaa"), 1.3984, {0.3780, 0.5345, 0.7559});  // exact x: 0.37796
  expect_printed(method(doc, "rva"), 1.2217, {0.2857, 0.4286, 0.8571});
  // Ri-M solves the same stationarity condition: where it converges it is Ri-RV's answer.
  const json& rim = method(doc, "ri-m");
  if (rim.at("status") == "ok") {
    const Eigen::Vector3d a = vec3(rim.at("rotvec")), b = vec3(method(doc, "ri-rv").at("rotvec"));
    EXPECT_LE((a - b).norm(), 1e-9);
  } else {
    EXPECT_FALSE(rim.at("message").get<std::string>().empty());
  }
}

TEST(CliJsonPaper, Table1TestCase1) {
  const json doc = average_json({dataset("case1.csv")});
  for (const char* id : {"eu-svd", "eu-pd", "ri-m", "ri-rv", "qaa"})
    expect_printed(method(doc, id), 0.4084, {0, 0, 1});
  expect_printed(method(doc, "rva"), 0.3927, {0, 0, 1});
}

// The pendulum swings about one hinge: every average lies about it.
TEST(CliJsonPaper, PendulumAveragesLieAboutTheHinge) {
  const json doc = average_json({dataset("pendulum.csv")});
  const Eigen::Vector3d hinge = Eigen::Vector3d(0.06137, -0.99338, -0.09713).normalized();
  for (const json& m : doc.at("methods")) {
    SCOPED_TRACE(m.at("id").get<std::string>());
    ASSERT_EQ(m.at("status"), "ok") << m.at("message");
    const double cosine = std::abs(vec3(m.at("axis")).dot(hinge));
    EXPECT_GE(cosine, std::cos(1.0 * kPi / 180.0));
  }
}

// The half-turns about x, y and z: the mean matrix is -I/3, det < 0. Eu-PD must fail
// (Eq. 3 needs det > 0) and Eu-SVD's projection is not unique; the exit code is still 0.
TEST(CliJsonPaper, FailedMethodsAreReportedWithNulls) {
  TempDir dir;
  const std::string path = dir.write("pi.csv", "qw,qx,qy,qz\n0,1,0,0\n0,0,1,0\n0,0,0,1\n");
  const json doc = average_json({path});
  for (const json& m : doc.at("methods")) check_method_shape(m);
  EXPECT_EQ(method(doc, "eu-pd").at("status"), "failed");
  EXPECT_EQ(method(doc, "eu-svd").at("status"), "failed");
  EXPECT_EQ(method(doc, "rva").at("status"), "ok");
}

// An iteration limit too small to converge is reported in the status, with a reason.
TEST(CliJsonPaper, IterationLimitIsReportedNotHidden) {
  const json doc = average_json({dataset("case2.csv"), "--max-iterations", "1"});
  for (const json& m : doc.at("methods")) {
    check_method_shape(m);
    if (m.at("status") != "ok") {
      EXPECT_FALSE(m.at("message").get<std::string>().empty());
    }
  }
  EXPECT_EQ(method(doc, "ri-l1").at("status"), "not-converged");  // Weiszfeld is linear
}

// The iterative methods say whether the global minimum is certified, and why: "global
// minimum (all samples within 90 deg of it)" or "not certified (a sample is X deg away,
// >= 90)". Either claim is checked against the reported residuals, also when the iteration
// limit is tight and the first start does not converge.
TEST(CliJsonPaper, CertificationClaimsAgreeWithResiduals) {
  for (const char* name : {"case1", "case2", "case3", "pendulum"}) {
    for (const char* limit : {"1", "2", "100"}) {
      const json doc = average_json({dataset(std::string(name) + ".csv"), "--methods",
                                     "ri-m,ri-rv,ri-l1", "--max-iterations", limit});
      for (const json& m : doc.at("methods")) {
        if (m.at("status") != "ok") continue;
        SCOPED_TRACE(std::string(name) + " --max-iterations " + limit + " " + m.dump());
        const std::string msg = m.at("message");
        const double max_deg = m.at("residual_deg").at("max");
        if (msg.find("not certified") != std::string::npos) {
          EXPECT_GE(max_deg, 90.0 - 1e-9);
        } else if (msg.find("global minimum") != std::string::npos) {
          EXPECT_LT(max_deg, 90.0);
        }
      }
    }
  }
}

// File names are bytes, not necessarily UTF-8; --json must still print a document.
TEST(CliJsonPaper, NonUtf8FileNameStillGivesJson) {
  TempDir dir;
  const std::string path = dir.write("caf\xE9.csv", "qw,qx,qy,qz\n1,0,0,0\n");  // Latin-1 e-acute
  const RunResult r = run_rotavg({"average", path, "--json", "--methods", "qaa"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json doc = json::parse(r.out);
  EXPECT_EQ(doc.at("methods").size(), 1u);
}

}  // namespace
}  // namespace rotavg::cli_test
