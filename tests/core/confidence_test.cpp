// Confidence regions (issue 11): the asymptotic formulas against known
// variances and against the bootstrap, their invariances, and the bootstrap's
// reproducibility.
#include "rotavg/core/confidence.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <stdexcept>

#include "confidence/confidence_impl.hpp"
#include "rotavg/core/angles.hpp"
#include "tangent_noise.hpp"

namespace rotavg {
namespace {

const char* const kMethods[] = {"eu-svd", "eu-pd", "ri-m", "ri-rv", "qaa", "rva", "ri-l1"};

double relative_difference(const Mat3& a, const Mat3& b) { return (a - b).norm() / b.norm(); }

Confidence region_of(const std::string& id, const RotationSet& set,
                     const ConfidenceOptions& options = {}) {
  const MethodResult r = average(id, set);
  EXPECT_EQ(r.status, Status::ok) << id;
  const ConfidenceOutcome out = confidence_region(id, set, r.rotation, options);
  EXPECT_TRUE(out.region.has_value()) << id << ": " << out.reason;
  return out.region.value_or(Confidence{});
}

TEST(Quantiles, KnownValues) {
  EXPECT_NEAR(detail::chi_square3_quantile(0.95), 7.814727903251178, 1e-9);
  EXPECT_NEAR(detail::chi_square3_quantile(0.5), 2.365973884375338, 1e-9);
  EXPECT_NEAR(detail::chi_square2_quantile(0.95), 5.991464547107979, 1e-12);
  EXPECT_NEAR(detail::normal_quantile(0.975), 1.959963984540054, 1e-9);
  // Hotelling: 3 * 9 / 7 * F(3, 7; 0.95) = 3.857 * 4.3468; t(0.975, 29)^2; chi-square limit.
  EXPECT_NEAR(detail::hotelling_quantile(0.95, 3, 10), 27.0 / 7.0 * 4.346831, 1e-4);
  EXPECT_NEAR(detail::hotelling_quantile(0.95, 1, 30), 2.045229642 * 2.045229642, 1e-6);
  EXPECT_NEAR(detail::hotelling_quantile(0.95, 2, 1e7), detail::chi_square2_quantile(0.95), 1e-4);
}

// Isotropic noise of sigma: every mean's covariance is sigma^2 / n I (the
// median's 3-D efficiency is 0.85 or so, Brown 1983: larger).
TEST(Asymptotic, IsotropicNoiseGivesSigmaSquaredOverN) {
  test::NoiseSource src(11);
  const double sigma = to_radians(3.0);
  const int n = 2000;
  const RotationSet set = test::tangent_noise(src, src.rotation(), n, sigma * Mat3::Identity());
  const Mat3 expected = sigma * sigma / n * Mat3::Identity();
  for (const char* id : kMethods) {
    const Confidence c = region_of(id, set);
    if (std::string(id) == "ri-l1") {
      const double ratio = c.covariance.trace() / expected.trace();
      EXPECT_GT(ratio, 1.05) << id;
      EXPECT_LT(ratio, 1.4) << id;
    } else {
      EXPECT_LT(relative_difference(c.covariance, expected), 0.1) << id << "\n" << c.covariance;
    }
    EXPECT_NEAR(c.semi_axes(0) / std::sqrt(7.8147 * sigma * sigma / n), 1.0, 0.2) << id;
    EXPECT_EQ(c.kind, ConfidenceKind::asymptotic);
    EXPECT_EQ(c.replicates, 0);
  }
}

// The sandwich sees anisotropy: standard deviations 6, 3 and 1 degrees along x, y, z.
TEST(Asymptotic, AnisotropicNoiseGivesItsShape) {
  test::NoiseSource src(12);
  const Vec3 sd(to_radians(6.0), to_radians(3.0), to_radians(1.0));
  const int n = 3000;
  const RotationSet set = test::tangent_noise(src, Quat::Identity(), n, sd.asDiagonal());
  const Confidence c = region_of("ri-rv", set);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(std::sqrt(c.covariance(k, k) * n) / sd(k), 1.0, 0.08) << k;
    EXPECT_NEAR(std::abs(c.directions(k, k)), 1.0, 0.01) << c.directions;  // largest along x
  }
}

// Asymptotic and bootstrap are two independent computations of one covariance.
TEST(Bootstrap, AgreesWithAsymptoticOnALargeSet) {
  test::NoiseSource src(13);
  const Vec3 sd(to_radians(8.0), to_radians(4.0), to_radians(2.0));
  const RotationSet set = test::tangent_noise(src, src.rotation(), 600, sd.asDiagonal());
  ConfidenceOptions boot;
  boot.kind = ConfidenceKind::bootstrap;
  boot.replicates = 400;
  for (const char* id : kMethods) {
    const Confidence a = region_of(id, set);
    const Confidence b = region_of(id, set, boot);
    EXPECT_LT(relative_difference(b.covariance, a.covariance), 0.25) << id;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(b.semi_axes(k) / a.semi_axes(k), 1.0, 0.25) << id;
    EXPECT_NEAR(b.angle_high - b.angle_low, a.angle_high - a.angle_low,
                0.25 * (a.angle_high - a.angle_low))
        << id;
    EXPECT_NEAR(b.axis_cone, a.axis_cone, 0.3 * a.axis_cone) << id;
    EXPECT_EQ(b.replicates, 400);
  }
}

TEST(Asymptotic, InvariantToWeightScaleAndQuaternionSign) {
  test::NoiseSource src(14);
  RotationSet set =
      test::tangent_noise(src, src.rotation(), 200, to_radians(10.0) * Mat3::Identity());
  for (std::size_t i = 0; i < set.size(); ++i) set.weights.push_back(0.5 + src.uniform());
  RotationSet scaled = set, flipped = set;
  for (double& w : scaled.weights) w *= 0x1p400 * 3.7;
  for (std::size_t i = 0; i < set.size(); i += 2) flipped.rotations[i].coeffs() *= -1;
  for (const char* id : kMethods) {
    const Confidence c = region_of(id, set);
    EXPECT_LT(relative_difference(region_of(id, scaled).covariance, c.covariance), 1e-9) << id;
    EXPECT_LT(relative_difference(region_of(id, flipped).covariance, c.covariance), 1e-9) << id;
    EXPECT_NEAR(c.effective_n, detail::effective_sample_count(scaled), 1e-9);
    EXPECT_LT(c.effective_n, 200.0);
  }
}

// Weights that put twice the weight on half the samples make the region wider
// than equal weights (fewer effective samples), as the sandwich says.
TEST(Asymptotic, UnequalWeightsWidenTheRegion) {
  test::NoiseSource src(15);
  RotationSet set =
      test::tangent_noise(src, Quat::Identity(), 400, to_radians(5.0) * Mat3::Identity());
  const double equal = region_of("ri-rv", set).covariance.trace();
  for (std::size_t i = 0; i < set.size(); ++i) set.weights.push_back(i % 2 ? 1.0 : 9.0);
  const double unequal = region_of("ri-rv", set).covariance.trace();
  // Var of a weighted mean: sigma^2 sum w^2 / (sum w)^2 = sigma^2 / n_eff, n_eff = 400 * 100/164.
  EXPECT_NEAR(unequal / equal, 1.64, 0.2);
}

TEST(Bootstrap, SameBitsForASeedOnAnyThreadCount) {
  test::NoiseSource src(16);
  RotationSet set =
      test::tangent_noise(src, src.rotation(), 150, to_radians(20.0) * Mat3::Identity());
  for (std::size_t i = 0; i < set.size(); ++i) set.weights.push_back(src.uniform());
  ConfidenceOptions boot;
  boot.kind = ConfidenceKind::bootstrap;
  boot.replicates = 64;
  boot.seed = 12345;
  const int saved = omp_get_max_threads();
  for (const char* id : kMethods) {
    const Quat q = average(id, set).rotation;
    omp_set_num_threads(1);
    const Confidence one = *confidence_region(id, set, q, boot).region;
    omp_set_num_threads(2);
    const Confidence two = *confidence_region(id, set, q, boot).region;
    omp_set_num_threads(4);
    const Confidence four = *confidence_region(id, set, q, boot).region;
    for (const Confidence* c : {&two, &four}) {
      EXPECT_EQ(c->covariance, one.covariance) << id;
      EXPECT_EQ(c->semi_axes, one.semi_axes) << id;
      EXPECT_EQ(c->angle_low, one.angle_low) << id;
      EXPECT_EQ(c->angle_high, one.angle_high) << id;
      EXPECT_EQ(c->axis_cone, one.axis_cone) << id;
    }
    boot.seed = 54321;
    EXPECT_NE(confidence_region(id, set, q, boot).region->covariance, one.covariance) << id;
    boot.seed = 12345;
  }
  omp_set_num_threads(saved);
}

// The bootstrap draws samples, not weights: scaled weights give the same region.
TEST(Bootstrap, InvariantToWeightScale) {
  test::NoiseSource src(19);
  RotationSet set =
      test::tangent_noise(src, src.rotation(), 120, to_radians(15.0) * Mat3::Identity());
  for (std::size_t i = 0; i < set.size(); ++i) set.weights.push_back(0.2 + src.uniform());
  RotationSet scaled = set;
  for (double& w : scaled.weights) w *= 1e6;
  ConfidenceOptions boot;
  boot.kind = ConfidenceKind::bootstrap;
  boot.replicates = 100;
  for (const char* id : kMethods) {
    const Confidence a = region_of(id, set, boot), b = region_of(id, scaled, boot);
    EXPECT_LT(relative_difference(b.covariance, a.covariance), 1e-8) << id;
  }
}

TEST(Confidence, RejectsBadOptions) {
  test::NoiseSource src(1);
  const RotationSet set = test::tangent_noise(src, Quat::Identity(), 10, Mat3::Identity() * 0.1);
  for (double level : {0.0, 1.0, -0.5, 1.5, std::nan("")}) {
    ConfidenceOptions o;
    o.level = level;
    EXPECT_THROW(confidence_region("ri-rv", set, Quat::Identity(), o), std::invalid_argument);
  }
  ConfidenceOptions o;
  o.kind = ConfidenceKind::bootstrap;
  o.replicates = 0;
  EXPECT_THROW(confidence_region("ri-rv", set, Quat::Identity(), o), std::invalid_argument);
}

TEST(Confidence, SaysWhyThereIsNoRegion) {
  RotationSet three;
  for (int i = 0; i < 3; ++i) three.rotations.push_back(quat_from_rotvec(Vec3(0.1 * i, 0, 0)));
  std::vector<MethodResult> results = average_all({"ri-rv"}, three);
  add_confidence(results, three, {});
  EXPECT_FALSE(results[0].confidence.has_value());
  EXPECT_NE(results[0].message.find("no confidence region: "), std::string::npos);
  EXPECT_NE(results[0].message.find("4 effective samples"), std::string::npos);

  RotationSet same;
  same.rotations.assign(10, quat_from_rotvec(Vec3(0.3, 0.2, 0.1)));
  for (const char* id : kMethods) {
    const ConfidenceOutcome out = confidence_region(id, same, average(id, same).rotation, {});
    EXPECT_FALSE(out.region.has_value()) << id;
    EXPECT_FALSE(out.reason.empty()) << id;
  }
}

// The angle interval holds the estimate's angle; the cone is the whole sphere
// when the region holds the identity.
TEST(Confidence, AngleIntervalAndAxisCone) {
  test::NoiseSource src(17);
  const Quat truth = quat_from_rotvec(Vec3(0, 0, to_radians(30.0)));
  const RotationSet set = test::tangent_noise(src, truth, 100, to_radians(2.0) * Mat3::Identity());
  const MethodResult r = average("ri-rv", set);
  const Confidence c = *confidence_region("ri-rv", set, r.rotation, {}).region;
  const double angle = rotation_angle(r.rotation);
  EXPECT_LT(c.angle_low, angle);
  EXPECT_GT(c.angle_high, angle);
  // sd of the angle ~ 2 deg / sqrt(100): half-width 1.96 * 0.2 deg.
  EXPECT_NEAR(to_degrees(c.angle_high - c.angle_low) / 2, 1.96 * 0.2, 0.08);
  // Cone: sqrt(chi2_2) * 0.2 deg across, seen from 30 deg away.
  EXPECT_NEAR(to_degrees(c.axis_cone),
              to_degrees(std::atan(2.4477 * to_radians(0.2) / to_radians(30.0))), 0.3);
  const RotationSet near_identity =
      test::tangent_noise(src, Quat::Identity(), 100, to_radians(2.0) * Mat3::Identity());
  const Confidence z =
      *confidence_region("ri-rv", near_identity, average("ri-rv", near_identity).rotation, {})
           .region;
  EXPECT_DOUBLE_EQ(z.axis_cone, kPi);
}

TEST(Dispersion, PrincipalAxesAndStandardDeviations) {
  test::NoiseSource src(18);
  const Vec3 sd(to_radians(10.0), to_radians(5.0), to_radians(1.0));
  Mat3 rot = matrix_from_rotvec(Vec3(0.3, -0.2, 0.5));
  const Quat truth = src.rotation();
  const RotationSet set = test::tangent_noise(src, truth, 20000, rot * Mat3(sd.asDiagonal()));
  const Dispersion d = dispersion(set, average("ri-rv", set).rotation);
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(d.std_dev(k) / sd(k), 1.0, 0.03) << k;
    EXPECT_NEAR(std::abs(d.axes.col(k).dot(rot.col(k))), 1.0, 1e-3) << k;
  }
}

}  // namespace
}  // namespace rotavg
