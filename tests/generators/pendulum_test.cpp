// The simulated pendulum of test case 4 (Section 4.5) and the rigid fit behind it.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "rotavg/core/angles.hpp"
#include "rotavg/core/generators.hpp"

namespace rotavg {
namespace {

// Signed rotation angle about a unit axis, from the quaternion directly.
double angle_about(const Quat& q, const Vec3& axis) {
  const Quat c = q.w() < 0 ? Quat(-q.coeffs()) : q;
  return 2.0 * std::atan2(c.vec().dot(axis), c.w());
}

TEST(Pendulum, DefaultKeepsAboutTheRightHalf) {
  const RotationSet set = generate_pendulum();
  EXPECT_GE(set.size(), 2000u);
  EXPECT_LE(set.size(), 2200u);
  ASSERT_EQ(set.labels.size(), set.size());
  EXPECT_TRUE(set.weights.empty());
}

TEST(Pendulum, AxesLieAlongTheHinge) {
  const PendulumOptions o;
  const Vec3 n = o.hinge_axis.normalized();
  const RotationSet set = generate_pendulum(o);
  double max_off = 0.0, max_angle = 0.0;
  for (const Quat& q : set.rotations) {
    EXPECT_NEAR(q.norm(), 1.0, 1e-12);
    const Eigen::AngleAxisd aa(q);
    const Vec3 v = aa.axis() * aa.angle();
    EXPECT_GT(v.dot(n), 0.0);                                // the positive half only
    max_off = std::max(max_off, (v - v.dot(n) * n).norm());  // off-axis part, radians
    max_angle = std::max(max_angle, aa.angle());
    if (aa.angle() > 0.1) {
      EXPECT_GT(aa.axis().dot(n), std::cos(0.2));
    }
  }
  // Marker noise of 0.5 mm over a ~0.1 m marker spread: milliradians off the axis.
  EXPECT_LT(max_off, 0.03);
  EXPECT_GT(max_angle, 0.4);  // it does swing
}

TEST(Pendulum, LabelsAreFrameTimes) {
  PendulumOptions o;
  o.positive_only = false;
  const RotationSet set = generate_pendulum(o);
  ASSERT_EQ(set.size(), static_cast<std::size_t>(o.frames));
  for (std::size_t i = 0; i < set.size(); ++i)
    EXPECT_NEAR(std::stod(set.labels[i]), i / o.rate_hz, 1e-9) << set.labels[i];
  EXPECT_EQ(set.labels[1], "0.002");
}

TEST(Pendulum, NoiseFreeFitRecoversTheSwing) {
  PendulumOptions o;
  o.marker_noise_m = 0.0;
  o.positive_only = false;
  o.frames = 600;
  const Vec3 n = o.hinge_axis.normalized();
  const RotationSet set = generate_pendulum(o);
  ASSERT_EQ(set.size(), 600u);
  for (int i = 0; i < o.frames; ++i) {
    const double t = i / o.rate_hz;
    const double want = o.offset_rad + o.amplitude_rad * std::exp(-t / o.decay_time_s) *
                                           std::cos(2 * kPi * o.frequency_hz * t + o.phase_rad);
    const Quat& q = set.rotations[i];
    EXPECT_NEAR(angle_about(q, n), want, 1e-12) << i;
    EXPECT_LE((q.vec() - q.vec().dot(n) * n).norm(), 1e-12) << i;
  }
}

TEST(Pendulum, ReproducibleForASeed) {
  PendulumOptions o;
  o.frames = 500;
  const RotationSet a = generate_pendulum(o), b = generate_pendulum(o);
  o.seed = 2;
  const RotationSet c = generate_pendulum(o);
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a.rotations[i].coeffs(), b.rotations[i].coeffs());
    EXPECT_EQ(a.labels[i], b.labels[i]);
  }
  bool differs = a.size() != c.size();
  for (std::size_t i = 0; !differs && i < a.size(); ++i)
    differs = a.rotations[i].coeffs() != c.rotations[i].coeffs();
  EXPECT_TRUE(differs);
}

TEST(Pendulum, RejectsBadOptions) {
  auto with = [](auto change) {
    PendulumOptions o;
    change(o);
    return o;
  };
  EXPECT_THROW(generate_pendulum(with([](PendulumOptions& o) { o.frames = 0; })),
               std::invalid_argument);
  EXPECT_THROW(generate_pendulum(with([](PendulumOptions& o) { o.rate_hz = 0; })),
               std::invalid_argument);
  EXPECT_THROW(generate_pendulum(with([](PendulumOptions& o) { o.hinge_axis = Vec3::Zero(); })),
               std::invalid_argument);
  EXPECT_THROW(generate_pendulum(with([](PendulumOptions& o) { o.marker_noise_m = -1; })),
               std::invalid_argument);
  EXPECT_THROW(generate_pendulum(with([](PendulumOptions& o) { o.decay_time_s = 0; })),
               std::invalid_argument);
}

TEST(RigidFit, RecoversARigidMotion) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int k = 0; k < 200; ++k) {
    const Quat r = Quat(u(rng), u(rng), u(rng), u(rng)).normalized();
    const Vec3 shift(u(rng), u(rng), u(rng));
    std::vector<Vec3> p, y;
    for (int j = 0; j < 3 + k % 5; ++j) {
      p.emplace_back(u(rng), u(rng), u(rng));
      y.push_back(r * p.back() + shift);
    }
    const Quat fit = fit_rigid_rotation(p, y);
    EXPECT_LE((fit.toRotationMatrix() - r.toRotationMatrix()).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(RigidFit, AlwaysProper) {
  // A mirrored point set has a reflection as its best orthogonal fit; the fit
  // must still be a rotation.
  const std::vector<Vec3> p = {{1, 0, 0}, {0, 2, 0}, {0, 0, 3}, {1, 1, 1}};
  std::vector<Vec3> y;
  for (const Vec3& v : p) y.emplace_back(-v.x(), v.y(), v.z());
  const Quat fit = fit_rigid_rotation(p, y);
  ASSERT_TRUE(fit.coeffs().allFinite());
  EXPECT_NEAR(fit.toRotationMatrix().determinant(), 1.0, 1e-12);
  EXPECT_THROW(fit_rigid_rotation({{0, 0, 0}, {1, 0, 0}}, {{0, 0, 0}, {1, 0, 0}}),
               std::invalid_argument);
  EXPECT_THROW(fit_rigid_rotation(p, {{0, 0, 0}}), std::invalid_argument);
}

}  // namespace
}  // namespace rotavg
