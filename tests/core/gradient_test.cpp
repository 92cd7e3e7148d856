// The paper's gradient (Eq. 16) against finite differences of Eq. 14, and its
// limits: estimate angle 0, a sample at the estimate, a sample near pi.
#include <gtest/gtest.h>

#include "rotavg/core/angles.hpp"
#include "rotavg/core/riemannian_gradient.hpp"
#include "test_sets.hpp"

namespace rotavg {
namespace {

double cost(const RotationSet& set, const Vec3& phi) {  // Eq. 14
  const Quat q = quat_from_rotvec(phi);
  double f = 0;
  for (std::size_t i = 0; i < set.size(); ++i) {
    const double d = geodesic_distance(q, set.rotations[i]);
    f += set.weight(i) * d * d;
  }
  return f;
}

Vec3 finite_difference_gradient(const RotationSet& set, const Vec3& phi) {
  Vec3 g;
  const double h = 1e-6;
  for (int k = 0; k < 3; ++k) {
    Vec3 e = Vec3::Zero();
    e(k) = h;
    g(k) = (cost(set, phi + e) - cost(set, phi - e)) / (2 * h);
  }
  return g;
}

TEST(Gradient, Equation16MatchesFiniteDifferencesOfEquation14) {
  std::mt19937_64 rng(3);
  for (int trial = 0; trial < 40; ++trial) {
    const RotationSet set = test::clustered(rng, test::random_rotation(rng), 15, 0.7);
    std::uniform_real_distribution<double> u(-1.5, 1.5);
    const Vec3 phi(u(rng), u(rng), u(rng));
    const Vec3 analytic = -eq18_sum(set, phi);  // Eq. 15: grad f = -sum (dphi/sin dphi) g_i
    const Vec3 numeric = finite_difference_gradient(set, phi);
    EXPECT_LT((analytic - numeric).norm(), 1e-6 * std::max(1.0, numeric.norm())) << trial;
  }
}

TEST(Gradient, FiniteAtEstimateAngleZero) {
  std::mt19937_64 rng(5);
  const RotationSet set = test::clustered(rng, Quat::Identity(), 10, 0.5);
  for (double t : {0.0, 1e-12, 1e-7, 1e-3}) {
    const Vec3 phi = Vec3(1, 2, -1).normalized() * t;
    const Vec3 g = eq18_sum(set, phi);
    ASSERT_TRUE(g.allFinite()) << t;
    const Vec3 fd = -finite_difference_gradient(set, phi + Vec3(2e-6, 0, 0));
    EXPECT_LT((g - fd).norm(), 1e-4) << t;  // close to the gradient just beside it
  }
  // At exactly zero, g_i reduces to 2 sin(phi_i) f_i (Eq. 16 with phi -> 0).
  const EstimateTerms e0 = estimate_terms(Vec3::Zero());
  const Quat s = quat_from_rotvec(Vec3(0.3, -0.2, 0.5));
  const AxisAngle aa = axis_angle_from_quat(s);
  EXPECT_LT((g_vector(e0, s) - 2 * std::sin(aa.angle) * aa.axis).norm(), 1e-15);
}

TEST(Gradient, SampleAtTheEstimateContributesNothing) {
  const Vec3 phi(0.4, -0.3, 0.2);
  RotationSet set;
  set.rotations = {quat_from_rotvec(phi)};
  EXPECT_LT(eq18_sum(set, phi).norm(), 1e-14);
}

TEST(Gradient, SampleNearPiStaysFiniteAndCorrect) {
  const Vec3 phi(0.2, 0.1, -0.3);
  for (double gap : {1e-3, 1e-6}) {
    RotationSet set;
    // A sample at relative angle pi - gap from the estimate.
    set.rotations = {quat_from_rotvec(phi) * quat_from_rotvec(Vec3(0, 0, kPi - gap))};
    const Vec3 g = eq18_sum(set, phi);
    ASSERT_TRUE(g.allFinite());
    // |grad f| = 2 dphi |grad dphi| and grad dphi has unit length in body coordinates.
    const Vec3 fd = finite_difference_gradient(set, phi);
    EXPECT_LT((-g - fd).norm(), 1e-3 * fd.norm()) << gap;
  }
}

}  // namespace
}  // namespace rotavg
