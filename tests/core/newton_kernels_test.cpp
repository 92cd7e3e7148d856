// The vectorised Newton kernels of ri-rv, ri-m and ri-l1 against the
// definitions of their sums, computed another way: costs and the largest
// angle from Eigen's angular distance, Eq. 18 from the serial eq18_sum, log
// and unit sums from rotvec_from_quat, and the Hessians of (1/2) d^2 and of d
// by central differences of their gradients; for every tail length, weighted
// (zeros included) and not, samples near and far; the cut locus, and a
// sample at the estimate.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <vector>

#include "methods/l1_stats.hpp"
#include "methods/log_stats.hpp"
#include "methods/rotvec_stats.hpp"
#include "rotavg/core/angles.hpp"
#include "rotavg/core/rotation.hpp"
#include "rotavg/core/rotation_set.hpp"

namespace rotavg {
namespace {

using detail::RvStats;

RvStats kernel(const RotationSet& set, const Vec3& phi, std::size_t b, std::size_t e) {
  return detail::rotvec_stats(set.rotations.data(), set.weighted() ? set.weights.data() : nullptr,
                              b, e, quat_from_rotvec(phi), estimate_terms(phi));
}

detail::LogStats log_kernel(const RotationSet& set, const Vec3& phi, std::size_t b, std::size_t e) {
  return detail::log_stats(set.rotations.data(), set.weighted() ? set.weights.data() : nullptr, b,
                           e, quat_from_rotvec(phi));
}

detail::L1Stats l1_kernel(const RotationSet& set, const Vec3& phi, std::size_t b, std::size_t e) {
  return detail::l1_stats(set.rotations.data(), set.weighted() ? set.weights.data() : nullptr, b, e,
                          quat_from_rotvec(phi));
}

// The body-frame gradient of (1/2) d^2 at q exp(delta): -log((q exp(delta))* q_i).
Vec3 half_squared_gradient(const Quat& q, const Vec3& delta, const Quat& qi) {
  return -rotvec_from_quat((q * quat_from_rotvec(delta)).conjugate() * qi);
}

// ... and of d itself: -u, the unit vector of that log.
Vec3 distance_gradient(const Quat& q, const Vec3& delta, const Quat& qi) {
  return half_squared_gradient(q, delta, qi).normalized();
}

// Central differences of `gradient` with step h: 1e-6, or a thousandth of the
// angle to the sample where d's curvature (1 / d) varies faster.
template <class Gradient>
Mat3 finite_difference_hessian(const Quat& q, const Quat& qi, Gradient gradient) {
  const double h = std::min(1e-6, 1e-3 * q.angularDistance(qi));
  Mat3 out;
  for (int k = 0; k < 3; ++k) {
    const Vec3 d = h * Vec3::Unit(k);
    out.col(k) = (gradient(q, d, qi) - gradient(q, -d, qi)) / (2 * h);
  }
  return 0.5 * (out + out.transpose());
}

Mat3 finite_difference_hessian(const Quat& q, const Quat& qi) {
  return finite_difference_hessian(q, qi, half_squared_gradient);
}

struct Reference {
  double cost = 0, max_angle = 0;
  Vec3 log_sum = Vec3::Zero();
  Mat3 hessian = Mat3::Zero();
  // ri-l1's: sum w d, sum w u, sum w / d, sum w Hess d
  double l1_cost = 0, inverse_sum = 0;
  Vec3 unit_sum = Vec3::Zero();
  Mat3 l1_hessian = Mat3::Zero();
};

Reference reference(const RotationSet& set, const Vec3& phi, std::size_t b, std::size_t e) {
  const Quat q = quat_from_rotvec(phi);
  Reference r;
  for (std::size_t i = b; i < e; ++i) {
    const double w = set.weight(i);
    if (w == 0) continue;
    const double angle = q.angularDistance(set.rotations[i]);
    r.cost += w * angle * angle;
    r.max_angle = std::max(r.max_angle, angle);
    r.hessian += w * finite_difference_hessian(q, set.rotations[i]);
    r.log_sum += w * rotvec_from_quat(q.conjugate() * set.rotations[i]);
    r.l1_cost += w * angle;
    r.inverse_sum += w / angle;
    r.unit_sum += w * rotvec_from_quat(q.conjugate() * set.rotations[i]).normalized();
    r.l1_hessian += w * finite_difference_hessian(q, set.rotations[i], distance_gradient);
  }
  return r;
}

RotationSet subset(const RotationSet& set, std::size_t b, std::size_t e) {
  RotationSet out;
  out.rotations.assign(set.rotations.begin() + b, set.rotations.begin() + e);
  if (set.weighted()) out.weights.assign(set.weights.begin() + b, set.weights.begin() + e);
  return out;
}

// Samples about `phi`, from near it to 3 rad away (short of the cut locus,
// where the differences would straddle it), every fourth weight zero when weighted.
RotationSet samples(std::mt19937_64& rng, const Vec3& phi, std::size_t n, bool weighted) {
  std::normal_distribution<double> g;
  std::uniform_real_distribution<double> u(0.0, 3.0);
  RotationSet set;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3 axis = Vec3(g(rng), g(rng), g(rng)).normalized();
    const double angle = i % 5 == 0 ? 1e-6 * u(rng) : u(rng);
    Quat s = quat_from_rotvec(phi) * quat_from_rotvec(angle * axis);
    if (i % 3 == 0) s.coeffs() = -s.coeffs();  // either sign of the quaternion
    set.rotations.push_back(s);
    if (weighted) set.weights.push_back(i % 4 == 0 ? 0.0 : u(rng));
  }
  return set;
}

TEST(NewtonKernels, MatchesTheDefinitionsOfItsSumsForEveryTailLength) {
  std::mt19937_64 rng(11);
  for (bool weighted : {false, true}) {
    for (std::size_t n = 0; n <= 21; ++n) {
      const Vec3 phi(0.4, -1.1, 0.7);
      const RotationSet set = samples(rng, phi, n + 6, weighted);
      const std::size_t b = 3, e = 3 + n;
      const RvStats got = kernel(set, phi, b, e);
      const Reference want = reference(set, phi, b, e);
      const std::string what = "n " + std::to_string(n) + (weighted ? ", weighted" : "");
      const double scale = 1.0 + static_cast<double>(n);
      EXPECT_NEAR(got.cost, want.cost, 1e-12 * scale * 9) << what;
      EXPECT_NEAR(got.max_angle, want.max_angle, 1e-13) << what;
      EXPECT_LT((got.eq18 - eq18_sum(subset(set, b, e), phi)).norm(), 1e-12 * scale) << what;
      EXPECT_LT((got.hessian - want.hessian).norm(), 1e-6 * scale) << what;
      EXPECT_EQ(got.at_pi, 0) << what;
      EXPECT_EQ(got.cut_sum, Vec3::Zero()) << what;
      const detail::LogStats log = log_kernel(set, phi, b, e);
      EXPECT_EQ(log.cost, got.cost) << what;  // the same terms in the same lanes
      EXPECT_EQ(log.max_angle, got.max_angle) << what;
      EXPECT_LT((log.log_sum - want.log_sum).norm(), 1e-12 * scale) << what;
      EXPECT_LT((log.hessian - want.hessian).norm(), 1e-6 * scale) << what;
      EXPECT_EQ(log.at_pi, 0) << what;
      EXPECT_EQ(log.at_pi_index, -1) << what;
      const detail::L1Stats l1 = l1_kernel(set, phi, b, e);
      EXPECT_NEAR(l1.cost, want.l1_cost, 1e-12 * scale * 3) << what;
      EXPECT_EQ(l1.max_angle, got.max_angle) << what;
      EXPECT_NEAR(l1.inverse_sum, want.inverse_sum, 1e-9 * want.inverse_sum) << what;
      EXPECT_LT((l1.unit_sum - want.unit_sum).norm(), 1e-9 * scale) << what;
      // The differences of d's gradient near a sample 1e-7 rad away keep 1e-6 of 1 / d.
      EXPECT_LE((l1.hessian - want.l1_hessian).norm(), 1e-5 * want.l1_hessian.norm()) << what;
      EXPECT_EQ(l1.at_pi, 0) << what;
      EXPECT_EQ(l1.coincident_weight, 0.0) << what;
    }
  }
}

TEST(NewtonKernels, ASampleOnTheCutLocusPullsAlongItsAxisAndIsCounted) {
  const Vec3 phi(0.3, 0.2, -0.5);
  const Quat q = quat_from_rotvec(phi);
  const Vec3 axis = Vec3(1, 2, 2) / 3.0;
  RotationSet set;
  set.rotations = {q * quat_from_rotvec(kPi * axis), q * quat_from_rotvec(0.5 * axis),
                   q * quat_from_rotvec(kPi * Vec3::UnitX())};
  set.weights = {2.0, 1.0, 0.0};  // the last one, on the cut locus too, weighs nothing
  const RvStats got = kernel(set, phi, 0, set.size());
  EXPECT_EQ(got.at_pi, 1);
  EXPECT_NEAR(got.max_angle, kPi, 1e-12);
  // The pull of pi u, u the relative axis (either sign: both are the cut's sides).
  EXPECT_NEAR(std::abs(got.cut_sum.dot(axis)), 2.0 * kPi, 1e-9);
  EXPECT_LT((got.cut_sum - got.cut_sum.dot(axis) * axis).norm(), 1e-9);
  // Eq. 18 holds the sample off the cut locus only.
  RotationSet near;
  near.rotations = {set.rotations[1]};
  EXPECT_LT((got.eq18 - eq18_sum(near, phi)).norm(), 1e-14);
  // Its Hessian term is u u^T, weighted.
  const Mat3 want = 2.0 * axis * axis.transpose() + finite_difference_hessian(q, set.rotations[1]);
  EXPECT_LT((got.hessian - want).norm(), 1e-6);
  EXPECT_NEAR(got.cost, 2.0 * kPi * kPi + 0.25, 1e-12);
  // ri-m counts it, names the first (of non-zero weight), and leaves it out.
  const detail::LogStats log = log_kernel(set, phi, 0, set.size());
  EXPECT_EQ(log.at_pi, 1);
  EXPECT_EQ(log.at_pi_index, 0);
  EXPECT_LT((log.log_sum - rotvec_from_quat(q.conjugate() * set.rotations[1])).norm(), 1e-14);
  EXPECT_LT((log.hessian - finite_difference_hessian(q, set.rotations[1])).norm(), 1e-6);
  std::swap(set.weights[0], set.weights[2]);  // the weightless one first: 2 is the first counted
  std::swap(set.rotations[0], set.rotations[2]);
  EXPECT_EQ(log_kernel(set, phi, 0, set.size()).at_pi_index, 2);
  // ri-l1: the sample at pi pulls along u and adds no curvature.
  const detail::L1Stats l1 = l1_kernel(set, phi, 0, set.size());
  const Vec3 u1 = rotvec_from_quat(q.conjugate() * set.rotations[1]).normalized();
  EXPECT_EQ(l1.at_pi, 1);
  EXPECT_NEAR(std::abs((l1.unit_sum - u1).dot(axis)), 2.0, 1e-9);
  EXPECT_NEAR(l1.inverse_sum, 2.0 / kPi + 1.0 / 0.5, 1e-9);
  EXPECT_LT((l1.hessian - finite_difference_hessian(q, set.rotations[1], distance_gradient)).norm(),
            1e-6);
}

TEST(NewtonKernels, ASampleAtTheEstimateAddsTheIdentityAndNoPull) {
  const Vec3 phi(-0.2, 0.9, 0.1);
  RotationSet set;
  set.rotations = {quat_from_rotvec(phi)};
  const RvStats got = kernel(set, phi, 0, 1);
  EXPECT_LT((got.hessian - Mat3::Identity()).norm(), 1e-12);
  EXPECT_LT(got.eq18.norm(), 1e-14);
  EXPECT_EQ(got.cost, 0.0);
  EXPECT_EQ(got.at_pi, 0);
  const detail::LogStats log = log_kernel(set, phi, 0, 1);
  EXPECT_LT((log.hessian - Mat3::Identity()).norm(), 1e-12);
  EXPECT_LT(log.log_sum.norm(), 1e-15);
  // ri-l1: a coincident sample enters the subgradient test only.
  set.rotations.push_back(quat_from_rotvec(phi) * quat_from_rotvec(Vec3(0, 0.25, 0)));
  set.weights = {3.0, 1.0};
  const detail::L1Stats l1 = l1_kernel(set, phi, 0, 2);
  EXPECT_EQ(l1.coincident_weight, 3.0);
  EXPECT_NEAR(l1.cost, 0.25, 1e-15);
  EXPECT_NEAR(l1.inverse_sum, 4.0, 1e-12);
  EXPECT_LT((l1.unit_sum - Vec3(0, 1, 0)).norm(), 1e-15);
}

}  // namespace
}  // namespace rotavg
