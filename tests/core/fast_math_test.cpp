// The vectorisable atan2 kernel of the method loops against libm.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "methods/fast_math.hpp"
#include "rotavg/core/angles.hpp"

using rotavg::kPi;

namespace {

TEST(FastAtan2, WithinFourUlpOfLibmOverTheQuadrant) {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> angle(0.0, kPi / 2);
  std::uniform_real_distribution<double> scale(1e-3, 1e3);
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const double a = angle(rng), r = scale(rng);
    const double s = r * std::sin(a), c = r * std::cos(a);
    const double ref = std::atan2(s, c);
    const double err = std::abs(rotavg::detail::atan2_nonneg(s, c) - ref) / std::max(ref, 1e-300);
    worst = std::max(worst, err);
  }
  EXPECT_LT(worst, 4 * 2.220446049250313e-16);
}

TEST(FastAtan2, EdgesAreExact) {
  using rotavg::detail::atan2_nonneg;
  EXPECT_EQ(atan2_nonneg(0.0, 1.0), 0.0);
  EXPECT_EQ(atan2_nonneg(0.0, 0.0), 0.0);
  EXPECT_DOUBLE_EQ(atan2_nonneg(1.0, 0.0), kPi / 2);
  EXPECT_DOUBLE_EQ(atan2_nonneg(1.0, 1.0), kPi / 4);
  EXPECT_DOUBLE_EQ(atan2_nonneg(1e-300, 1.0), 1e-300);
}

}  // namespace

namespace {

// log_factor(w, |v|^2) * |v| is the rotation angle of the canonical unit
// quaternion (w, v); libm's atan2 is the second computation.
double reference_angle(double w, double s) { return 2.0 * std::atan2(s, w); }

TEST(LogFactor, AngleWithinFourUlpOfLibmOverZeroToPi) {
  std::mt19937_64 rng(2);
  std::uniform_real_distribution<double> angle(0.0, kPi);
  double worst = 0;
  for (int i = 0; i < 200000; ++i) {
    const double a = angle(rng);
    const double w = std::cos(a / 2), s = std::sin(a / 2);
    const double ref = reference_angle(w, s);
    const double got = rotavg::detail::log_factor(w, s * s) * s;
    worst = std::max(worst, std::abs(got - ref) / ref);
  }
  EXPECT_LT(worst, 4 * 2.220446049250313e-16);
}

TEST(LogFactor, ExactAtTheLimits) {
  using rotavg::detail::log_factor;
  EXPECT_DOUBLE_EQ(log_factor(1.0, 0.0), 2.0);  // angle 0: log q = 2 v
  EXPECT_DOUBLE_EQ(log_factor(0.0, 1.0), kPi);  // angle pi: |log q| = pi
  for (double a : {1e-9, 1e-6, 1e-3, kPi - 1e-9, kPi - 1e-12}) {
    const double w = std::cos(a / 2), s = std::sin(a / 2);
    EXPECT_NEAR(log_factor(w, s * s) * s, a, 4e-16 * a) << "angle " << a;
  }
}

}  // namespace
