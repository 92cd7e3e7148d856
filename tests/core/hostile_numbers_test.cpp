// Numbers that used to give a wrong `ok` (issue 23): weights equal but for
// their value, weights skewed onto a few samples, and rotation vectors on both
// sides of the 180-degree shell, where rva's arithmetic mean (Eq. 19) is near
// no sample.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstring>

#include "rotavg/core/methods.hpp"
#include "test_sets.hpp"

namespace rotavg {
namespace {

using test::all_ids;
using test::mentions;

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

const char* kShell = "both sides of the 180-degree shell";

// Equal weights are the unweighted mean bit for bit, whatever their value.
TEST(EqualWeights, AreTheUnweightedMeanBitForBit) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    std::mt19937_64 rng(seed);
    RotationSet set = test::clustered(rng, test::random_rotation(rng), 60, 0.2 * double(seed));
    const std::vector<MethodResult> base = average_all(all_ids(), set);
    for (double w : {1e300, 1e-300, 1.7e308, DBL_MAX, 3.0, 0.1, DBL_TRUE_MIN}) {
      set.weights.assign(set.size(), w);
      const std::vector<MethodResult> got = average_all(all_ids(), set);
      for (std::size_t m = 0; m < got.size(); ++m) {
        ASSERT_EQ(got[m].status, base[m].status) << got[m].id << " at weight " << w;
        for (int c = 0; c < 4; ++c)
          EXPECT_TRUE(same_bits(got[m].rotation.coeffs()[c], base[m].rotation.coeffs()[c]))
              << got[m].id << " at weight " << w << " seed " << seed;
        EXPECT_TRUE(same_bits(got[m].residual.rms, base[m].residual.rms)) << got[m].id;
        EXPECT_EQ(got[m].iterations, base[m].iterations) << got[m].id;
      }
    }
  }
}

// Unequal weights scaled by any factor: the same mean within the tolerance
// the README states (kScaleTolerance rad, measured here as well: a power of
// two is exact, any other factor rounds the weights once).
constexpr double kScaleTolerance = 1e-13;

TEST(UnequalWeights, ScaledGiveTheSameMeanWithinTheStatedTolerance) {
  double worst = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    std::mt19937_64 rng(seed);
    const double sigma = std::pow(10.0, -9.0 + 9.0 * double(seed % 10) / 9.0);  // 1e-9 .. 1 rad
    RotationSet set = test::clustered(rng, test::random_rotation(rng), 30 + int(seed), sigma);
    std::uniform_real_distribution<double> u(0.05, 2.0);
    set.weights.resize(set.size());
    for (double& w : set.weights) w = u(rng);
    const std::vector<MethodResult> base = average_all(all_ids(), set);
    const std::vector<double> unit = set.weights;
    for (double scale : {3.0, 0.1, 7.3e299 / 2, 1.3e-300, 1024.0}) {
      for (std::size_t i = 0; i < unit.size(); ++i) set.weights[i] = unit[i] * scale;
      const std::vector<MethodResult> got = average_all(all_ids(), set);
      for (std::size_t m = 0; m < got.size(); ++m) {
        if (got[m].status == Status::failed || base[m].status == Status::failed) continue;
        const double d = geodesic_distance(got[m].rotation, base[m].rotation);
        worst = std::max(worst, d);
        EXPECT_LT(d, kScaleTolerance) << got[m].id << " seed " << seed << " scale " << scale;
        if (scale == 1024.0) {  // a power of two: exact
          EXPECT_EQ(d, 0.0) << got[m].id << " seed " << seed;
        }
      }
    }
  }
  RecordProperty("worst_rad", std::to_string(worst));
  std::printf("largest difference under a weight scale: %.3g rad\n", worst);
}

TEST(SkewedWeights, AMeanCarriedByFewSamplesSaysSo) {
  std::mt19937_64 rng(5);
  RotationSet set = test::clustered(rng, test::random_rotation(rng), 100, 0.1);
  set.weights.assign(set.size(), 1.0);
  set.weights[7] = 1e12;  // as the reference frame of a marker fit used to weigh
  for (const MethodResult& r : average_all(all_ids(), set))
    EXPECT_TRUE(mentions(r, "effective sample size")) << r.id << ": " << r.message;
  // Ordinary unequal weights say nothing of the kind.
  std::uniform_real_distribution<double> u(0.5, 2.0);
  for (double& w : set.weights) w = u(rng);
  for (const MethodResult& r : average_all(all_ids(), set))
    EXPECT_FALSE(mentions(r, "effective sample size")) << r.id << ": " << r.message;
}

Quat rz(double degrees) { return quat_from_axis_angle(Vec3::UnitZ(), degrees * M_PI / 180); }

// Rz(179) and Rz(-179) are 2 degrees apart; rva's mean of their rotation
// vectors is the identity, 179 degrees from both: never a plain ok.
TEST(RvaShell, SamplesOnBothSidesOfTheShellAreCaveated) {
  RotationSet pair;
  pair.rotations = {rz(179), rz(-179)};
  RotationSet six;
  for (double d : {-1.2, -0.7, -0.2, 0.3, 0.8, 1.1}) six.rotations.push_back(rz(180 + d));
  for (const RotationSet* set : {&pair, &six}) {
    const std::vector<MethodResult> all = average_all(all_ids(), *set);
    for (const MethodResult& r : all) {
      if (r.id == "rva") {
        EXPECT_TRUE(mentions(r, kShell)) << r.message;
        EXPECT_GT(geodesic_distance(r.rotation, rz(180)), 1.0) << "rva is far: hence the caveat";
      } else if (r.id != "qaa") {
        EXPECT_LT(geodesic_distance(r.rotation, rz(180)), 0.03) << r.id;
      }
    }
  }
}

// Clouds near pi but on one side, and clouds elsewhere, carry no such caveat:
// seeded sets from 1e-9 rad to 0.3 rad about random axes.
TEST(RvaShell, OneSidedCloudsAreNotCaveated) {
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    std::mt19937_64 rng(seed);
    const double sigma = std::pow(10.0, -9.0 + 8.5 * double(seed % 12) / 11.0);
    const Vec3 axis = test::random_rotation(rng).vec().normalized();
    // The centre stays 6 sigma (and at least 1e-6 rad) inside the shell.
    const double angle = seed % 3 == 0 ? 1.0 : M_PI - std::max(6 * sigma * std::sqrt(3.0), 1e-6);
    const RotationSet set = test::clustered(rng, quat_from_axis_angle(axis, angle), 50, sigma);
    const MethodResult r = average("rva", set);
    EXPECT_FALSE(mentions(r, kShell)) << "seed " << seed << " sigma " << sigma << ": " << r.message;
  }
}

// A cloud centred on pi straddles the shell: seeded, any axis, any spread.
TEST(RvaShell, CloudsCentredOnPiAreCaveated) {
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    std::mt19937_64 rng(seed);
    const double sigma = std::pow(10.0, -6.0 + 5.5 * double(seed % 10) / 9.0);
    const Vec3 axis = test::random_rotation(rng).vec().normalized();
    const RotationSet set = test::clustered(rng, quat_from_axis_angle(axis, M_PI), 80, sigma);
    EXPECT_TRUE(mentions(average("rva", set), kShell)) << "seed " << seed << " sigma " << sigma;
  }
}

}  // namespace
}  // namespace rotavg
