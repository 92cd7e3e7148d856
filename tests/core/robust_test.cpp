// ri-trim and the outlier flags (issue 11): the robust mean resists outliers and
// says when most of the weight is rejected; the flags hold their level on clean
// data and find planted outliers.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <random>
#include <stdexcept>

#include "methods/robust_scale.hpp"
#include "rotavg/core/angles.hpp"
#include "rotavg/core/methods.hpp"
#include "rotavg/core/outliers.hpp"
#include "tangent_noise.hpp"

namespace rotavg {
namespace {

constexpr double kNoise = 5 * kPi / 180;  // inlier sigma per axis

// `inliers` samples truth * exp(N(0, kNoise^2 I)), then `outliers` at angles in
// [min_deg, 180] deg from the truth about random axes.
RotationSet planted(test::NoiseSource& src, const Quat& truth, int inliers, int outliers,
                    double min_deg) {
  RotationSet set = test::tangent_noise(src, truth, inliers, kNoise * Mat3::Identity());
  for (int i = 0; i < outliers; ++i) {
    const double angle = to_radians(min_deg + (180 - min_deg) * src.uniform());
    set.rotations.push_back(truth * quat_from_rotvec(angle * src.normal3().normalized()));
  }
  return set;
}

TEST(RobustMean, HasItsCatalogEntry) {
  const MethodInfo* m = find_method("ri-trim");
  ASSERT_NE(m, nullptr);
  EXPECT_FALSE(m->name.empty());
  EXPECT_NE(m->equation.find("Lee & Civera"), std::string::npos);
  EXPECT_FALSE(m->summary.empty());
}

TEST(RobustMean, ResistsHalfTheSamplesAsOutliersAndSaysSoWhenMost) {
  test::NoiseSource src(11);
  const Quat truth = src.rotation();
  const MethodResult half = average("ri-trim", planted(src, truth, 50, 50, 30));
  ASSERT_EQ(half.status, Status::ok) << half.message;
  EXPECT_LT(to_degrees(geodesic_distance(half.rotation, truth)), 3.0);
  EXPECT_NE(half.message.find("50 of 100 samples"), std::string::npos) << half.message;
  const MethodResult most = average("ri-trim", planted(src, truth, 30, 70, 30));
  ASSERT_EQ(most.status, Status::ok) << most.message;
  EXPECT_LT(to_degrees(geodesic_distance(most.rotation, truth)), 4.0);
  ASSERT_FALSE(most.warnings.empty());
  EXPECT_NE(most.warnings[0].find("more than half the weight"), std::string::npos);
}

// Without outliers it is the geodesic mean (ri-rv) of all samples: the 4.03 sigma cut
// keeps every sample of a Gaussian set of 100 (with probability 0.9).
TEST(RobustMean, EqualsTheGeodesicMeanOnCleanData) {
  test::NoiseSource src(12);
  const Quat truth = src.rotation();
  const RotationSet set = planted(src, truth, 100, 0, 30);
  const MethodResult trim = average("ri-trim", set), rv = average("ri-rv", set);
  EXPECT_LT(geodesic_distance(trim.rotation, rv.rotation), 1e-12) << trim.message;
  EXPECT_TRUE(trim.warnings.empty());
}

// A small clean set must not settle on a chance sub-cluster: the alternation restarted
// at twice the scale keeps the larger inlier set when the mixture model prefers it.
TEST(RobustMean, SmallCleanSetsKeepTheirSamples) {
  int kept_all = 0;
  const int trials = 200;
  for (int t = 0; t < trials; ++t) {
    test::NoiseSource src(7000 + t);
    const RotationSet set = planted(src, src.rotation(), 10, 0, 30);
    const MethodResult trim = average("ri-trim", set);
    kept_all += trim.message.rfind("10 of 10 samples", 0) == 0;
  }
  std::printf("clean sets of 10: all kept in %d of %d\n", kept_all, trials);
  EXPECT_GE(kept_all, trials * 90 / 100);  // 190 of 200 today
}

TEST(RobustMean, ZeroWeightOutliersAreAbsentOnes) {
  test::NoiseSource src(13);
  const Quat truth = src.rotation();
  RotationSet with = planted(src, truth, 40, 10, 30);
  RotationSet without;
  without.rotations.assign(with.rotations.begin(), with.rotations.begin() + 40);
  with.weights.assign(50, 1.0);
  for (int i = 40; i < 50; ++i) with.weights[i] = 0;
  EXPECT_LT(
      geodesic_distance(average("ri-trim", with).rotation, average("ri-trim", without).rotation),
      1e-12);
}

// Above 16384 samples the alternation settles on a key-chosen sample first, then on
// all samples from there. The answer must still be a fixed point on all of them (the
// geodesic mean of the samples within its own cut) and must not depend on the order
// or the signs of the samples.
TEST(RobustMean, LargeSetsSettleOnAllSamples) {
  test::NoiseSource src(14);
  const Quat truth = src.rotation();
  const RotationSet set = planted(src, truth, 24000, 16000, 30);
  const MethodResult trim = average("ri-trim", set);
  ASSERT_EQ(trim.status, Status::ok) << trim.message;
  EXPECT_LT(to_degrees(geodesic_distance(trim.rotation, truth)), 0.2);
  // Its cut, from the message ("... within C deg (4.033 sigma ..."), keeps the inliers
  // whose geodesic mean it is.
  const std::size_t at = trim.message.find(" within ");
  ASSERT_NE(at, std::string::npos) << trim.message;
  const double cut = to_radians(std::stod(trim.message.substr(at + 8)));
  RotationSet inliers;
  for (const Quat& q : set.rotations)
    if (geodesic_distance(q, trim.rotation) <= cut) inliers.rotations.push_back(q);
  EXPECT_NEAR(static_cast<double>(inliers.size()), 24000, 100);
  const MethodResult inner = average("ri-rv", inliers);
  EXPECT_LT(geodesic_distance(inner.rotation, trim.rotation), 1e-6);

  RotationSet shuffled = set;
  for (std::size_t i = shuffled.size() - 1; i > 0; --i)
    std::swap(
        shuffled.rotations[i],
        shuffled.rotations[static_cast<std::size_t>(src.uniform() * static_cast<double>(i + 1)) %
                           (i + 1)]);
  for (std::size_t i = 0; i < shuffled.size(); i += 3)
    shuffled.rotations[i].coeffs() *= -1;  // the same rotations
  const MethodResult again = average("ri-trim", shuffled);
  EXPECT_LT(geodesic_distance(again.rotation, trim.rotation), 1e-9);
}

// A given start (the bootstrap's: the estimate) replaces the search for one and
// reaches the same fixed point; from a start among the outliers it finds its own.
TEST(RobustMean, AGivenStartReachesTheSameFixedPoint) {
  test::NoiseSource src(16);
  const Quat truth = src.rotation();
  const RotationSet set = planted(src, truth, 60, 40, 30);
  const MethodResult searched = average("ri-trim", set);
  ASSERT_EQ(searched.status, Status::ok) << searched.message;
  SolverOptions from;
  from.start = searched.rotation * quat_from_rotvec(Vec3(0.02, -0.01, 0.015));
  const MethodResult started = average("ri-trim", set, from);
  ASSERT_EQ(started.status, Status::ok) << started.message;
  EXPECT_LT(geodesic_distance(started.rotation, searched.rotation), 1e-9);
  EXPECT_EQ(started.message.substr(0, 20), searched.message.substr(0, 20));
  from.start = set.rotations.back();  // an outlier: a core of its own, far from truth
  const MethodResult elsewhere = average("ri-trim", set, from);
  EXPECT_GT(to_degrees(geodesic_distance(elsewhere.rotation, truth)), 10.0) << elsewhere.message;
}

// The quantile's equal-weight path selects without sorting; it must give what the
// sorted walk gives, for every rank and weight, ties included.
TEST(RobustScale, EqualWeightQuantileIsTheSortedWalks) {
  std::mt19937_64 rng(15);
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t n = 1 + rng() % 300;
    const double w = trial % 3 == 0 ? 1.0 : std::ldexp(1.0 + (rng() % 1000) / 7.0, trial % 40 - 20);
    std::vector<std::pair<double, double>> vw;
    for (std::size_t i = 0; i < n; ++i) vw.emplace_back(static_cast<double>(rng() % 50) / 7, w);
    const double p = trial % 5 == 0 ? 1.0 : static_cast<double>(rng() % 1001) / 1000;
    std::vector<std::pair<double, double>> sorted = vw;
    std::sort(sorted.begin(), sorted.end());
    double total = 0, acc = 0, expected = sorted.back().first;
    for (const auto& e : sorted) total += e.second;
    for (const auto& e : sorted) {
      acc += e.second;
      if (acc >= p * total) {
        expected = e.first;
        break;
      }
    }
    EXPECT_EQ(detail::weighted_quantile(vw, p), expected) << "n " << n << " p " << p;
  }
}

// The level is the family-wise one: the share of clean sets with any flag at all.
TEST(OutlierFlags, HoldTheirLevelOnCleanGaussianData) {
  for (const double level : {0.01, 0.5}) {
    int sets_flagged = 0;
    const int trials = 200, n = 100;
    for (int t = 0; t < trials; ++t) {
      test::NoiseSource src(1000 + t);
      const RotationSet set = planted(src, src.rotation(), n, 0, 30);
      const OutlierFlags f = flag_outliers(set, level);
      EXPECT_EQ(f.method, "ri-trim");
      sets_flagged += f.count > 0;
    }
    const double rate = double(sets_flagged) / trials;
    std::printf("clean data, level %g: %.1f%% of the sets flagged\n", level, 100 * rate);
    if (level == 0.01) {
      EXPECT_LE(sets_flagged, 6);  // expected 2
    } else {  // not vacuous: near alpha, a little under (the F law of a new sample is wider)
      EXPECT_GE(rate, 0.2);
      EXPECT_LE(rate, 0.6);
    }
  }
}

TEST(OutlierFlags, FindPlantedOutliersBeyond30Degrees) {
  int found = 0, planted_count = 0;
  for (int t = 0; t < 200; ++t) {
    test::NoiseSource src(5000 + t);
    const int outliers = 5 + t % 40;  // 5% to 44% of the samples
    const RotationSet set = planted(src, src.rotation(), 100 - outliers, outliers, 30);
    const OutlierFlags f = flag_outliers(set, 0.01);
    for (int i = 100 - outliers; i < 100; ++i) found += f.flagged[i];
    planted_count += outliers;
  }
  const double rate = double(found) / planted_count;
  EXPECT_GE(rate, 0.95);
  std::printf("planted outliers >= 30 deg: %.2f%% flagged\n", 100 * rate);
}

// score = Mahalanobis distance of log(C^-1 R_i) to the inliers' mean against the covariance
// the flags report; the cut is that of Sidak's per-sample level.
TEST(OutlierFlags, ScoreIsTheMahalanobisDistance) {
  test::NoiseSource src(14);
  const RotationSet set = planted(src, src.rotation(), 60, 6, 40);
  const MethodResult trim = average("ri-trim", set);
  const OutlierFlags f = flag_outliers(set, trim.rotation, 0.05);
  ASSERT_EQ(f.score.size(), set.size());
  EXPECT_NEAR(std::pow(1 - f.sample_level, double(set.size())), 0.95, 1e-12);
  EXPECT_GT(f.threshold, std::sqrt(7.814727903));  // above chi^2_3's 95% point: family-wise
  EXPECT_GT(to_degrees(f.std_dev(2)), 3.0);
  EXPECT_LT(to_degrees(f.std_dev(0)), 7.0);
  const Mat3 inverse = f.covariance.inverse();
  std::size_t count = 0;
  for (std::size_t i = 0; i < set.size(); ++i) {
    const Vec3 e = rotvec_from_quat(trim.rotation.conjugate() * set.rotations[i]) - f.offset;
    EXPECT_NEAR(f.score[i], std::sqrt(e.dot(inverse * e)), 1e-9 * (1 + f.score[i]));
    EXPECT_EQ(bool(f.flagged[i]), f.score[i] > f.threshold);
    count += f.flagged[i];
  }
  EXPECT_EQ(count, f.count);
  for (int i = 60; i < 66; ++i) EXPECT_TRUE(f.flagged[i]) << i;
}

// A swing: its ends are no outliers; a sample off its line is. A hinge with no noise at
// all (degenerate): the rule of kDegenerateRatio, nothing flagged but what leaves the line.
TEST(OutlierFlags, FollowTheShapeOfTheSet) {
  for (const double noise_deg : {0.2, 0.0}) {
    test::NoiseSource src(21);
    const Quat truth = src.rotation();
    const Vec3 axis = Vec3(0.3, -0.9, 0.2).normalized();
    RotationSet set;
    for (int i = 0; i < 400; ++i) {
      const Vec3 v = to_radians(30) * std::sin(2 * kPi * src.uniform()) * axis +
                     to_radians(noise_deg) * src.normal3();
      set.rotations.push_back(truth * quat_from_rotvec(v));
    }
    EXPECT_EQ(flag_outliers(set, 0.01).count, 0u) << noise_deg;
    const Vec3 off = axis.unitOrthogonal();
    set.rotations.push_back(truth * quat_from_rotvec(to_radians(3) * off));
    const OutlierFlags f = flag_outliers(set, 0.01);
    EXPECT_EQ(f.count, 1u) << noise_deg;
    EXPECT_TRUE(f.flagged.back()) << noise_deg;
    EXPECT_EQ(f.degenerate, noise_deg == 0) << noise_deg;
    // The residual angle of that sample is a tenth of the swing's ends'.
    EXPECT_LT(residual_angles(set, f.center).back(), to_radians(5));
  }
}

// Close to the cloud (issue 29): 5 of 100 samples at a Mahalanobis distance of 5.64 (the
// chi^2_3 distance of a two-sided 5-sigma tail) are found nearly always (the best a
// family-wise cut allows is 97.9%, tools/outlier-power.py); a guard on the power the
// small-sample factor kReweightEfficiency costs.
TEST(OutlierFlags, FindSamplesAtFiveSigmaInSmallSets) {
  int found = 0, planted_count = 0;
  for (int t = 0; t < 200; ++t) {
    test::NoiseSource src(9000 + t);
    const Quat truth = src.rotation();
    RotationSet set = test::tangent_noise(src, truth, 95, kNoise * Mat3::Identity());
    for (int i = 0; i < 5; ++i)
      set.rotations.push_back(truth * quat_from_rotvec(5.64 * kNoise * src.normal3().normalized()));
    const OutlierFlags f = flag_outliers(set, 0.01);
    for (int i = 95; i < 100; ++i) found += f.flagged[i];
    planted_count += 5;
  }
  const double rate = double(found) / planted_count;
  std::printf("5 of 100 at 5.64 sigma: %.1f%% flagged\n", 100 * rate);
  EXPECT_GE(rate, 0.9);
}

// A swing of 30 samples is mostly its two ends (the arcsine law): a start on one end grows
// to the whole swing (the MCD's concentration steps), so the other end is never flagged.
TEST(OutlierFlags, SmallSwingsAreNotFlaggedFromOneEnd) {
  int sets_flagged = 0, most = 0;
  for (int t = 0; t < 400; ++t) {
    test::NoiseSource src(7919u * 30 + 104729u * t + 5);
    const Quat truth = src.rotation();
    const Vec3 axis = Vec3(0.3, -0.9, 0.2).normalized();
    RotationSet set;
    for (int i = 0; i < 30; ++i)
      set.rotations.push_back(
          truth * quat_from_rotvec(to_radians(30) * std::sin(2 * kPi * src.uniform()) * axis +
                                   to_radians(0.2) * src.normal3()));
    const OutlierFlags f = flag_outliers(set, 0.01);
    sets_flagged += f.count > 0;
    most = std::max(most, int(f.count));
  }
  EXPECT_LE(sets_flagged, 10);  // expected 4 at the level
  EXPECT_LE(most, 2);
}

// A subset's flags as flags of the whole set: rows left out are unflagged, NaN-scored.
TEST(OutlierFlags, OfASubsetSpreadOverTheWholeSet) {
  OutlierFlags sub;
  sub.score = {1.0, 9.0};
  sub.flagged = {0, 1};
  sub.count = 1;
  const OutlierFlags whole = flags_of_whole_set(sub, {1, 3}, 4);
  EXPECT_EQ(whole.flagged, (std::vector<char>{0, 0, 0, 1}));
  EXPECT_TRUE(std::isnan(whole.score[0]));
  EXPECT_EQ(whole.score[1], 1.0);
  EXPECT_EQ(whole.score[3], 9.0);
  EXPECT_EQ(whole.count, 1u);
}

// The ri-trim result a caller already holds is used, not computed again: the
// same flags; a failed one is an error that says so.
TEST(OutlierFlags, UseTheRiTrimResultGiven) {
  test::NoiseSource src(16);
  const RotationSet set = planted(src, src.rotation(), 50, 5, 40);
  const OutlierFlags computed = flag_outliers(set, 0.01);
  const std::vector<MethodResult> results = average_all({"ri-rv", "ri-trim"}, set);
  const OutlierFlags given = flag_outliers(set, 0.01, {}, results);
  EXPECT_EQ(given.flagged, computed.flagged);
  EXPECT_EQ(given.score, computed.score);
  // A different "ri-trim" result moves the centre: it is the one used.
  std::vector<MethodResult> moved = results;
  moved[1].rotation = results[0].rotation * quat_from_rotvec(Vec3(0.3, 0, 0));
  EXPECT_NE(flag_outliers(set, 0.01, {}, moved).score, computed.score);
  moved[1].status = Status::failed;
  moved[1].message = "cancelled";
  try {
    flag_outliers(set, 0.01, {}, moved);
    ADD_FAILURE() << "a failed ri-trim gave flags";
  } catch (const std::runtime_error& e) {
    EXPECT_STREQ(e.what(), "ri-trim failed: cancelled");
  }
}

TEST(OutlierFlags, BadLevelsAreErrors) {
  test::NoiseSource src(15);
  const RotationSet set = planted(src, src.rotation(), 10, 0, 30);
  for (double level : {0.0, 1.0, -0.5, 2.0, std::nan("")})
    EXPECT_THROW(flag_outliers(set, level), std::invalid_argument) << level;
}

}  // namespace
}  // namespace rotavg
