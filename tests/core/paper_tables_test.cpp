// The paper's numerical results: Table 1 (test case 1, with Eq. 29), Table 2
// (test case 3) and the fixed-axis baseline of Section 4.1.
#include <gtest/gtest.h>

#include <map>

#include "rotavg/core/angles.hpp"
#include "rotavg/core/methods.hpp"
#include "test_sets.hpp"

namespace rotavg {
namespace {

const std::vector<std::string> kBiInvariantAndQaa = {"eu-svd", "eu-pd", "ri-m", "ri-rv", "qaa"};

TEST(Table1, AllMethodsGivePrintedAngleAboutZ) {
  const RotationSet set = test::case1(50, kPi / 4, kPi / 3);
  for (const std::string& id : kBiInvariantAndQaa) {
    const MethodResult r = average(id, set);
    ASSERT_EQ(r.status, Status::ok) << id << ": " << r.message;
    const AxisAngle aa = axis_angle_from_quat(r.rotation);
    EXPECT_NEAR(aa.angle, 0.4084, 5e-5) << id;
    EXPECT_NEAR(aa.axis.z(), 1.0, 1e-12) << id;
  }
  const AxisAngle rva = axis_angle_from_quat(average("rva", set).rotation);
  EXPECT_NEAR(rva.angle, 0.3927, 5e-5);
  EXPECT_NEAR(rva.axis.z(), 1.0, 1e-12);
}

TEST(Table1, MatchesEquation29OverASweep) {
  for (int n : {2, 3, 7, 50, 201}) {
    for (double theta : {0.1, kPi / 4, 1.2, kPi / 2}) {
      for (double alpha : {0.2, kPi / 3, 1.3}) {
        const RotationSet set = test::case1(n, theta, alpha);
        const double expected = 2 * std::atan(std::cos(alpha) * std::tan(theta / 2));  // Eq. 29
        for (const std::string& id : kBiInvariantAndQaa) {
          const MethodResult r = average(id, set);
          ASSERT_EQ(r.status, Status::ok) << id << " n=" << n << " theta=" << theta;
          const Quat exact = quat_from_rotvec(Vec3(0, 0, expected));
          EXPECT_LT(test::angle_between(r.rotation, exact), 1e-10)
              << id << " n=" << n << " theta=" << theta << " alpha=" << alpha;
        }
        // rva: the mean rotation vector is theta cos(alpha) z exactly.
        const Quat rva_exact = quat_from_rotvec(Vec3(0, 0, theta * std::cos(alpha)));
        EXPECT_LT(test::angle_between(average("rva", set).rotation, rva_exact), 1e-12);
      }
    }
  }
}

void expect_axis_angle(const MethodResult& r, double angle, const Vec3& axis, double tol) {
  ASSERT_EQ(r.status, Status::ok) << r.id << ": " << r.message;
  const AxisAngle aa = axis_angle_from_quat(r.rotation);
  EXPECT_NEAR(aa.angle, angle, tol) << r.id;
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(aa.axis(k), axis(k), tol) << r.id << " axis " << k;
}

TEST(Table2, TestCase3ToPrintedDecimals) {
  const RotationSet set = test::case3();
  expect_axis_angle(average("eu-svd", set), 1.0065, Vec3(0.5774, 0.8165, 0), 5e-5);
  expect_axis_angle(average("eu-pd", set), 1.0065, Vec3(0.5774, 0.8165, 0), 5e-5);
  expect_axis_angle(average("ri-rv", set), 1.4556, Vec3(0.3567, 0.5045, 0.7863), 5e-5);
  // The paper's Ri-M failed here (MATLAB logm); Newton on Eq. 11 from rva converges.
  expect_axis_angle(average("ri-m", set), 1.4556, Vec3(0.3567, 0.5045, 0.7863), 5e-5);
  // The paper prints 0.3789; the exact first component is 0.37796.
  expect_axis_angle(average("qaa", set), 1.3984, Vec3(0.37796, 0.5345, 0.7559), 5e-5);
  expect_axis_angle(average("rva", set), 1.2217, Vec3(0.2857, 0.4286, 0.8571), 5e-5);
}

TEST(Table2, QaaOfTestCase3IsExactlyTheNormalisedSum) {
  // q3 = (0, 0, 0, 1) is orthogonal to the others' mean: the canonical sign is kept.
  const MethodResult r = average("qaa", test::case3());
  const Eigen::Vector4d sum(std::cos(kPi / 6) + std::cos(kPi / 4), std::sin(kPi / 6),
                            std::sin(kPi / 4), 1.0);
  const Eigen::Vector4d q = sum.normalized();
  EXPECT_NEAR(r.rotation.w(), q(0), 1e-15);
  EXPECT_NEAR(r.rotation.x(), q(1), 1e-15);
  EXPECT_NEAR(r.rotation.y(), q(2), 1e-15);
  EXPECT_NEAR(r.rotation.z(), q(3), 1e-15);
}

TEST(Baseline, FixedAxisGivesArithmeticMeanAngle) {
  const Vec3 axis = Vec3(0.3, -0.5, 0.8).normalized();
  RotationSet set;
  const std::vector<double> angles = {0.1, 0.35, 0.2, 0.9, 0.6, 0.45};
  double mean = 0;
  for (double a : angles) {
    set.rotations.push_back(quat_from_rotvec(a * axis));
    mean += a / angles.size();
  }
  double sum_sin = 0, sum_cos = 0, sum_sin_half = 0, sum_cos_half = 0;
  for (double a : angles) {
    sum_sin += std::sin(a), sum_cos += std::cos(a);
    sum_sin_half += std::sin(a / 2), sum_cos_half += std::cos(a / 2);
  }
  // Riemannian means and rva: the arithmetic mean angle. Euclidean means: the
  // angle of the mean of the 2-D rotation blocks. qaa: of the mean half-angle
  // unit vectors. The paper's "expected average" holds for the first exactly.
  const std::map<std::string, double> expected = {
      {"ri-m", mean},
      {"ri-rv", mean},
      {"rva", mean},
      {"eu-svd", std::atan2(sum_sin, sum_cos)},
      {"eu-pd", std::atan2(sum_sin, sum_cos)},
      {"qaa", 2 * std::atan2(sum_sin_half, sum_cos_half)}};
  for (const auto& [id, angle] : expected) {
    const MethodResult r = average(id, set);
    ASSERT_EQ(r.status, Status::ok) << id;
    const AxisAngle aa = axis_angle_from_quat(r.rotation);
    EXPECT_LT((aa.axis - axis).norm(), 1e-12) << id;
    EXPECT_NEAR(aa.angle, angle, 1e-12) << id;
    EXPECT_NEAR(aa.angle, mean, 1e-2) << id;  // and all agree with the paper's claim
  }
}

}  // namespace
}  // namespace rotavg
