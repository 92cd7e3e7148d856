// The twist angle of rotation.hpp against its definition: q built as
// swing(b, phi) * twist(a, theta) with b perpendicular to a gives back theta,
// for either quaternion sign, over random axes and angles up to pi.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "rotavg/core/angles.hpp"
#include "rotavg/core/rotation.hpp"
#include "test_helpers.hpp"

namespace rotavg {
namespace {

// theta and theta +- 2pi are one twist.
double angle_gap(double a, double b) {
  const double d = std::remainder(a - b, 2.0 * kPi);
  return std::abs(d);
}

TEST(TwistAngle, SwingTwistProductGivesTheTwistBack) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> twist(-kPi, kPi);
  std::uniform_real_distribution<double> swing(0.0, 0.99 * kPi);
  for (int k = 0; k < 2000; ++k) {
    const Vec3 a = test::random_unit(rng);
    const Vec3 b = a.cross(test::random_unit(rng)).normalized();
    const double theta = k % 50 == 0 ? 1e-9 : twist(rng);
    const Quat q = quat_from_axis_angle(b, swing(rng)) * quat_from_axis_angle(a, theta);
    EXPECT_LE(angle_gap(twist_angle(q, a), theta), 1e-9) << "k " << k;
    EXPECT_LE(angle_gap(twist_angle(Quat(-q.coeffs()), a), theta), 1e-9) << "k " << k;
    const double got = twist_angle(q, a);
    EXPECT_TRUE(got > -kPi && got <= kPi);
  }
}

TEST(TwistAngle, RotationAboutTheAxisIsItsSignedAngle) {
  const Vec3 z(0, 0, 1);
  for (double deg : {-179.0, -90.0, -1e-7, 0.0, 1e-7, 45.0, 179.0}) {
    const double rad = to_radians(deg);
    EXPECT_NEAR(twist_angle(quat_from_axis_angle(z, rad), z), rad, 1e-14);
    // About the opposite axis the sign flips.
    EXPECT_NEAR(twist_angle(quat_from_axis_angle(z, rad), -z), -rad, 1e-14);
  }
  // A rotation about a perpendicular axis has no twist.
  EXPECT_EQ(twist_angle(quat_from_axis_angle(Vec3(1, 0, 0), 1.0), z), 0.0);
  // A half turn about a perpendicular axis: no twist defined, 0 by convention.
  EXPECT_EQ(twist_angle(quat_from_axis_angle(Vec3(1, 0, 0), kPi), z), 0.0);
}

}  // namespace
}  // namespace rotavg
