// Test cases 1-3 against their definitions in the paper (Sections 4.2-4.4) and
// the portable normal sampler behind test case 2.
#include "rotavg/core/generators.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "rotavg/core/angles.hpp"

namespace rotavg {
namespace {

// Rodrigues' formula, independent of the library's conversions.
Mat3 rodrigues(const Vec3& unit_axis, double angle) {
  Mat3 k;
  k << 0, -unit_axis.z(), unit_axis.y(), unit_axis.z(), 0, -unit_axis.x(), -unit_axis.y(),
      unit_axis.x(), 0;
  return Mat3::Identity() + std::sin(angle) * k + (1.0 - std::cos(angle)) * k * k;
}

double max_abs(const Mat3& m) { return m.cwiseAbs().maxCoeff(); }

TEST(Case1, MatchesItsDefinition) {
  for (int n : {1, 2, 7, 50}) {
    for (double theta : {kPi / 4, 0.3, kPi}) {
      for (double alpha : {kPi / 3, 0.0, 1.2}) {
        const RotationSet set = generate_case1(n, theta, alpha);
        ASSERT_EQ(set.size(), static_cast<std::size_t>(n));
        EXPECT_TRUE(set.weights.empty());
        for (int i = 1; i <= n; ++i) {
          const double beta = 2.0 * (i - 1) * kPi / n;  // b_i = 2 (i - 1) pi / N
          const Vec3 axis(std::sin(alpha) * std::cos(beta), std::sin(alpha) * std::sin(beta),
                          std::cos(alpha));
          const Mat3 got = set.rotations[i - 1].toRotationMatrix();
          EXPECT_LE(max_abs(got - rodrigues(axis, theta)), 1e-14) << n << " " << i;
        }
      }
    }
  }
}

TEST(Case1, DefaultsAreThePapers) {
  const RotationSet def = generate_case1();
  const RotationSet paper = generate_case1(50, kPi / 4, kPi / 3);
  ASSERT_EQ(def.size(), 50u);
  for (std::size_t i = 0; i < def.size(); ++i)
    EXPECT_EQ(def.rotations[i].coeffs(), paper.rotations[i].coeffs());
}

TEST(Case1, RejectsBadParameters) {
  EXPECT_THROW(generate_case1(0, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(generate_case1(-3, 1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(generate_case1(5, std::nan(""), 1.0), std::invalid_argument);
  EXPECT_THROW(generate_case1(5, 1.0, INFINITY), std::invalid_argument);
}

TEST(Case2, DefaultMeanIsThePapers) {
  const Vec3 m = case2_default_mean();
  EXPECT_NEAR(m.norm(), kPi / 5, 1e-15);
  EXPECT_NEAR(m.x(), m.y(), 0.0);
  EXPECT_NEAR(m.y(), m.z(), 0.0);
  EXPECT_GT(m.x(), 0.0);
}

TEST(Case2, SampleIsCentredOnTheMeanWithSigma) {
  const Vec3 mean_rv(0.4, -0.9, 1.3);
  const double sigma = 0.2;
  const int n = 40000;
  const RotationSet set = generate_case2(n, sigma, mean_rv, 7);
  ASSERT_EQ(set.size(), static_cast<std::size_t>(n));
  // R_i = Rbar exp(phi_i): the perturbations phi_i = log(Rbar^T R_i) ~ N(0, sigma^2 I).
  const Mat3 rbar_t = rodrigues(mean_rv.normalized(), mean_rv.norm()).transpose();
  Vec3 sum = Vec3::Zero();
  Mat3 second = Mat3::Zero();
  Eigen::Vector4d quat_sum = Eigen::Vector4d::Zero();
  for (const Quat& q : set.rotations) {
    EXPECT_NEAR(q.norm(), 1.0, 1e-14);
    const Eigen::AngleAxisd rel(Mat3(rbar_t * q.toRotationMatrix()));
    const Vec3 phi = rel.axis() * rel.angle();
    sum += phi;
    second += phi * phi.transpose();
    quat_sum += (q.w() < 0 ? -1.0 : 1.0) * Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
  }
  const double tol_mean = 5.0 * sigma / std::sqrt(n);
  EXPECT_LE((sum / n).cwiseAbs().maxCoeff(), tol_mean);
  const Mat3 cov = second / n;
  EXPECT_LE(max_abs(cov - sigma * sigma * Mat3::Identity()), 0.05 * sigma * sigma);
  // The symmetric spread averages out: the normalised quaternion sum lands on Rbar.
  quat_sum.normalize();
  const Quat qbar(quat_sum[0], quat_sum[1], quat_sum[2], quat_sum[3]);
  EXPECT_LE(max_abs(qbar.toRotationMatrix() - rbar_t.transpose()), 0.01);
}

TEST(Case2, ReproducibleForASeed) {
  const Vec3 m = case2_default_mean();
  const RotationSet a = generate_case2(100, 0.2, m, 42);
  const RotationSet b = generate_case2(100, 0.2, m, 42);
  const RotationSet c = generate_case2(100, 0.2, m, 43);
  ASSERT_EQ(a.size(), 100u);
  int differ = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.rotations[i].coeffs(), b.rotations[i].coeffs());
    differ += a.rotations[i].coeffs() != c.rotations[i].coeffs();
  }
  EXPECT_EQ(differ, 100);
}

TEST(Case2, ZeroSigmaGivesTheMean) {
  const Vec3 m(0.1, 0.2, -0.3);
  const RotationSet set = generate_case2(5, 0.0, m, 1);
  for (const Quat& q : set.rotations)
    EXPECT_LE(max_abs(q.toRotationMatrix() - rodrigues(m.normalized(), m.norm())), 1e-15);
}

TEST(Case2, RejectsBadParameters) {
  const Vec3 m = case2_default_mean();
  EXPECT_THROW(generate_case2(0, 0.2, m, 1), std::invalid_argument);
  EXPECT_THROW(generate_case2(10, -0.1, m, 1), std::invalid_argument);
  EXPECT_THROW(generate_case2(10, std::nan(""), m, 1), std::invalid_argument);
  EXPECT_THROW(generate_case2(10, 0.2, Vec3(INFINITY, 0, 0), 1), std::invalid_argument);
}

TEST(Case3, IsThreePrincipalRotations) {
  const RotationSet set = generate_case3();
  ASSERT_EQ(set.size(), 3u);
  EXPECT_LE(max_abs(set.rotations[0].toRotationMatrix() - rodrigues(Vec3::UnitX(), kPi / 3)),
            1e-15);
  EXPECT_LE(max_abs(set.rotations[1].toRotationMatrix() - rodrigues(Vec3::UnitY(), kPi / 2)),
            1e-15);
  EXPECT_LE(max_abs(set.rotations[2].toRotationMatrix() - rodrigues(Vec3::UnitZ(), kPi)), 1e-15);
}

TEST(NormalSampler, HasStandardNormalMoments) {
  NormalSampler normal(123);
  const int n = 200000;
  double sum = 0, sum2 = 0, sum4 = 0;
  int within_one = 0;
  for (int i = 0; i < n; ++i) {
    const double x = normal();
    ASSERT_TRUE(std::isfinite(x));
    sum += x;
    sum2 += x * x;
    sum4 += x * x * x * x;
    within_one += std::abs(x) < 1.0;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.015);
  EXPECT_NEAR(sum4 / n, 3.0, 0.1);
  EXPECT_NEAR(static_cast<double>(within_one) / n, std::erf(1.0 / std::sqrt(2.0)), 0.005);
}

TEST(NormalSampler, UniformIsInUnitInterval) {
  NormalSampler s(5);
  double lo = 1, hi = 0;
  for (int i = 0; i < 100000; ++i) {
    const double u = s.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    lo = std::min(lo, u);
    hi = std::max(hi, u);
  }
  EXPECT_LT(lo, 1e-3);
  EXPECT_GT(hi, 1 - 1e-3);
}

}  // namespace
}  // namespace rotavg
