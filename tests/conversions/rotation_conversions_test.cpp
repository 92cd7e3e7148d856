// Round trips of the conversions in rotation.hpp over angles in [0, pi] (exactly 0,
// 1e-9 and pi included) and many random axes, checked against Rodrigues' formula.
#include <gtest/gtest.h>

#include <cmath>

#include "rotavg/core/rotation.hpp"
#include "test_helpers.hpp"

namespace rotavg {
namespace {

using rotavg::kPi;

constexpr double kTol = 1e-12;
constexpr int kAxes = 200;

// Rotation vectors at exactly pi have two valid logs, v and -v.
double rotvec_error(const Vec3& got, const Vec3& want, double angle) {
  const double direct = (got - want).norm();
  return angle == kPi ? std::min(direct, (got + want).norm()) : direct;
}

TEST(RotationConversions, RotvecQuatRoundTrip) {
  std::mt19937_64 rng(1);
  for (int k = 0; k < kAxes; ++k) {
    const Vec3 axis = test::random_unit(rng);
    for (double angle : test::test_angles()) {
      const Vec3 v = axis * angle;
      const Quat q = quat_from_rotvec(v);
      ASSERT_TRUE(test::all_finite(q));
      EXPECT_NEAR(q.norm(), 1.0, kTol);
      const Vec3 back = rotvec_from_quat(q);
      ASSERT_TRUE(back.allFinite());
      EXPECT_LE(rotvec_error(back, v, angle), kTol) << "angle " << angle;
      // The sign of the quaternion does not change the log.
      EXPECT_LE(rotvec_error(rotvec_from_quat(Quat(-q.coeffs())), v, angle), kTol);
      // A non-unit quaternion of the same rotation gives the same log.
      EXPECT_LE(rotvec_error(rotvec_from_quat(Quat(3.5 * q.coeffs())), v, angle), kTol);
    }
  }
}

TEST(RotationConversions, MatricesMatchRodrigues) {
  std::mt19937_64 rng(2);
  for (int k = 0; k < kAxes; ++k) {
    const Vec3 axis = test::random_unit(rng);
    for (double angle : test::test_angles()) {
      const Mat3 ref = test::rodrigues(axis, angle);
      const Vec3 v = axis * angle;
      EXPECT_LE((matrix_from_rotvec(v) - ref).cwiseAbs().maxCoeff(), kTol);
      EXPECT_LE((matrix_from_quat(quat_from_rotvec(v)) - ref).cwiseAbs().maxCoeff(), kTol);
      const Vec3 back = rotvec_from_matrix(ref);
      ASSERT_TRUE(back.allFinite());
      EXPECT_LE(rotvec_error(back, v, angle), kTol) << "angle " << angle;
    }
  }
}

TEST(RotationConversions, QuatMatrixRoundTrip) {
  std::mt19937_64 rng(3);
  for (int k = 0; k < kAxes; ++k) {
    const Vec3 axis = test::random_unit(rng);
    for (double angle : test::test_angles()) {
      const Quat q = quat_from_rotvec(axis * angle);
      const Quat back = quat_from_matrix(matrix_from_quat(q));
      ASSERT_TRUE(test::all_finite(back));
      EXPECT_GE(back.w(), 0.0);
      EXPECT_NEAR(back.norm(), 1.0, kTol);
      EXPECT_LE(test::quat_distance(back, q), kTol) << "angle " << angle;
    }
  }
}

TEST(RotationConversions, QuatFromMatrixNearPi) {
  std::mt19937_64 rng(4);
  for (int k = 0; k < kAxes; ++k) {
    const Vec3 axis = test::random_unit(rng);
    // Exactly pi as 2 n n^T - I, plus pi - 10^-e approached from below.
    std::vector<std::pair<Mat3, double>> cases = {
        {2.0 * axis * axis.transpose() - Mat3::Identity(), kPi}};
    for (int e = 2; e <= 16; ++e) {
      const double angle = kPi - std::pow(10.0, -e);
      cases.emplace_back(test::rodrigues(axis, angle), angle);
    }
    for (const auto& [m, angle] : cases) {
      const Quat q = quat_from_matrix(m);
      ASSERT_TRUE(test::all_finite(q));
      const AxisAngle aa = axis_angle_from_quat(q);
      EXPECT_NEAR(aa.angle, angle, kTol);
      // At pi the axis sign is free; below pi it must be the input's.
      const double axis_err = angle == kPi
                                  ? std::min((aa.axis - axis).norm(), (aa.axis + axis).norm())
                                  : (aa.axis - axis).norm();
      EXPECT_LE(axis_err, kTol) << "angle " << angle;
      EXPECT_LE((matrix_from_quat(q) - m).cwiseAbs().maxCoeff(), kTol);
    }
  }
}

TEST(RotationConversions, AxisAngleRoundTrip) {
  std::mt19937_64 rng(5);
  for (int k = 0; k < kAxes; ++k) {
    const Vec3 axis = test::random_unit(rng);
    const double scale = 0.1 + k;  // the axis need not be unit
    for (double angle : test::test_angles()) {
      const Quat q = quat_from_axis_angle(scale * axis, angle);
      ASSERT_TRUE(test::all_finite(q));
      const AxisAngle aa = axis_angle_from_quat(q);
      ASSERT_TRUE(aa.axis.allFinite());
      EXPECT_NEAR(aa.axis.norm(), 1.0, kTol);
      EXPECT_NEAR(aa.angle, angle, kTol);
      if (angle == 0.0) {
        EXPECT_EQ(aa.axis, Vec3(1, 0, 0));
      } else if (angle == kPi) {
        EXPECT_LE(std::min((aa.axis - axis).norm(), (aa.axis + axis).norm()), kTol);
      } else {
        EXPECT_LE((aa.axis - axis).norm(), kTol) << "angle " << angle;
      }
      EXPECT_NEAR(rotation_angle(q), angle, kTol);
      EXPECT_NEAR(rotation_angle(Quat(-q.coeffs())), angle, kTol);
    }
  }
}

TEST(RotationConversions, ZeroAxisNeedsZeroAngle) {
  EXPECT_LE(test::quat_distance(quat_from_axis_angle(Vec3::Zero(), 0.0), Quat::Identity()), 0.0);
  EXPECT_THROW(quat_from_axis_angle(Vec3::Zero(), 1.0), std::invalid_argument);
}

TEST(RotationConversions, CanonicalPicksOneHemisphere) {
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 1000; ++k) {
    const Quat q = Quat(u(rng), u(rng), u(rng), u(rng)).normalized();
    const Quat a = canonical(q), b = canonical(Quat(-q.coeffs()));
    EXPECT_GE(a.w(), 0.0);
    EXPECT_EQ(a.coeffs(), b.coeffs());
    EXPECT_LE(test::quat_distance(a, q), 0.0);
  }
  // w == 0 (angle exactly pi): the first non-zero of x, y, z becomes positive.
  EXPECT_EQ(canonical(Quat(0, 0, -0.6, 0.8)).coeffs(), Quat(0, 0, 0.6, -0.8).coeffs());
  EXPECT_EQ(canonical(Quat(0, -1, 0, 0)).coeffs(), Quat(0, 1, 0, 0).coeffs());
  EXPECT_EQ(canonical(Quat(0, 0.6, -0.8, 0)).coeffs(), Quat(0, 0.6, -0.8, 0).coeffs());
}

TEST(RotationConversions, GeodesicDistanceIsRelativeAngle) {
  std::mt19937_64 rng(7);
  for (int k = 0; k < kAxes; ++k) {
    const Quat a = quat_from_rotvec(test::random_unit(rng) * 2.0);
    const Vec3 axis = test::random_unit(rng);
    for (double angle : test::test_angles()) {
      const Quat b = a * quat_from_rotvec(axis * angle);
      EXPECT_NEAR(geodesic_distance(a, b), angle, kTol);
      EXPECT_NEAR(geodesic_distance(b, a), angle, kTol);
      EXPECT_NEAR(geodesic_distance(a, Quat(-b.coeffs())), angle, kTol);
    }
  }
}

TEST(RotationConversions, SincIsExactNearZero) {
  for (double x : {0.0, 1e-300, 1e-9, 1e-5, 9.99e-5, 1e-4, 1.01e-4, 1e-3, 0.5, 1.0, 3.0, kPi}) {
    const long double lx = x;
    const double ref = x == 0.0 ? 1.0 : static_cast<double>(std::sin(lx) / lx);
    EXPECT_NEAR(sinc(x), ref, 2e-16) << x;
    EXPECT_EQ(sinc(-x), sinc(x));
  }
}

}  // namespace
}  // namespace rotavg
