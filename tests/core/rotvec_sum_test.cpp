// The vectorised rotation-vector sum (rva's kernel) against a plain loop over
// Eigen's AngleAxis, with and without weights, for every tail length.
#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "methods/rotvec_sum.hpp"
#include "rotavg/core/angles.hpp"

using rotavg::kPi;

namespace {

using rotavg::Quat;
using rotavg::Vec3;

std::vector<Quat> random_quats(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::vector<Quat> out;
  for (std::size_t i = 0; i < n; ++i)
    out.push_back(Quat(g(rng), g(rng), g(rng), g(rng)).normalized());
  return out;
}

Vec3 reference_sum(const std::vector<Quat>& q, const std::vector<double>& w, std::size_t b,
                   std::size_t e) {
  Vec3 sum = Vec3::Zero();
  for (std::size_t i = b; i < e; ++i) {
    const Quat c = q[i].w() < 0 ? Quat(-q[i].coeffs()) : q[i];
    const Eigen::AngleAxisd aa(c);
    sum += (w.empty() ? 1.0 : w[i]) * aa.angle() * aa.axis();
  }
  return sum;
}

TEST(RotvecSum, MatchesAngleAxisForEveryTailLength) {
  const auto q = random_quats(64, 3);
  for (std::size_t n = 0; n <= 40; ++n) {
    const Vec3 got = rotavg::detail::weighted_rotvec_sum(q.data(), nullptr, 3, 3 + n).sum;
    EXPECT_LT((got - reference_sum(q, {}, 3, 3 + n)).norm(), 1e-13 * (1.0 + n)) << "n = " << n;
  }
}

TEST(RotvecSum, AppliesWeights) {
  const auto q = random_quats(1001, 4);
  std::vector<double> w(q.size());
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 3.0);
  for (double& x : w) x = u(rng);
  const Vec3 got = rotavg::detail::weighted_rotvec_sum(q.data(), w.data(), 0, q.size()).sum;
  const Vec3 ref = reference_sum(q, w, 0, q.size());
  EXPECT_LT((got - ref).norm(), 1e-12 * ref.norm());
  EXPECT_GT((got - rotavg::detail::weighted_rotvec_sum(q.data(), nullptr, 0, q.size()).sum).norm(),
            1.0);
}

TEST(RotvecSum, QAndMinusQGiveTheSameVector) {
  auto q = random_quats(17, 6);
  const Vec3 before = rotavg::detail::weighted_rotvec_sum(q.data(), nullptr, 0, q.size()).sum;
  for (std::size_t i = 0; i < q.size(); i += 2) q[i].coeffs() *= -1.0;
  const Vec3 after = rotavg::detail::weighted_rotvec_sum(q.data(), nullptr, 0, q.size()).sum;
  EXPECT_LT((before - after).norm(), 1e-14 * before.norm());
}

TEST(RotvecSum, ExactAtAngleZeroAndPi) {
  const std::vector<Quat> q = {Quat::Identity(), Quat(0.0, 0.0, 0.0, 1.0),
                               Quat(0.0, 0.6, 0.8, 0.0)};
  EXPECT_EQ(rotavg::detail::weighted_rotvec_sum(q.data(), nullptr, 0, 1).sum, Vec3::Zero());
  EXPECT_LT(
      (rotavg::detail::weighted_rotvec_sum(q.data(), nullptr, 1, 2).sum - Vec3(0, 0, kPi)).norm(),
      1e-15);
  EXPECT_LT(
      (rotavg::detail::weighted_rotvec_sum(q.data(), nullptr, 2, 3).sum - Vec3(0.6, 0.8, 0) * kPi)
          .norm(),
      1e-15);
}

// A rotation by exactly pi: q and -q (w = +0 and -0) give the canonical +pi axis,
// in the vector lanes and in the tail alike, and each is counted as near pi.
TEST(RotvecSum, RotationByPiIsSignFree) {
  for (std::size_t n : {1, 3, 8, 11, 24}) {
    std::vector<Quat> q;
    for (std::size_t i = 0; i < n; ++i) {
      const double s = i % 2 ? -1.0 : 1.0;
      q.emplace_back(s * 0.0, s * -0.6, s * 0.0, s * 0.8);  // pi about (-0.6, 0, 0.8)
    }
    const auto got = rotavg::detail::weighted_rotvec_sum(q.data(), nullptr, 0, n);
    EXPECT_LT((got.sum - double(n) * kPi * Vec3(0.6, 0, -0.8)).norm(), 1e-13 * n) << n;
    EXPECT_EQ(got.near_pi, double(n));
  }
}

}  // namespace
