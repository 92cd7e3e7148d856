// Edges where a method used to return a wrong number as `ok`: weights at the
// ends of the double range, rotations by exactly pi, tiny spreads, and sets
// with no meaningful mean.
#include <gtest/gtest.h>

#include <cfloat>
#include <regex>
#include <stdexcept>

#include "rotavg/core/methods.hpp"
#include "test_sets.hpp"

namespace rotavg {
namespace {

using test::all_ids;
using test::mentions;

TEST(WeightScale, WeightsWhoseSumOverflowsGiveTheUnweightedMean) {
  std::mt19937_64 rng(11);
  RotationSet set = test::clustered(rng, test::random_rotation(rng), 40, 0.3);
  const std::vector<MethodResult> base = average_all(all_ids(), set);
  for (double w : {DBL_MAX, DBL_MAX / 2, 1e300, 1e-300, 1e-320, DBL_TRUE_MIN}) {
    set.weights.assign(set.size(), w);
    const std::vector<MethodResult> got = average_all(all_ids(), set);
    for (std::size_t m = 0; m < got.size(); ++m) {
      ASSERT_EQ(got[m].status, base[m].status) << got[m].id << " at weight " << w;
      if (got[m].status == Status::failed) continue;
      EXPECT_LT(geodesic_distance(got[m].rotation, base[m].rotation), 1e-12)
          << got[m].id << " at weight " << w;
      EXPECT_NEAR(got[m].residual.rms, base[m].residual.rms, 1e-12) << got[m].id;
    }
  }
}

TEST(WeightScale, AllZeroWeightsAreAnInputError) {
  RotationSet set = test::case3();
  set.weights.assign(3, 0.0);
  for (const std::string& id : all_ids()) EXPECT_THROW(average(id, set), std::invalid_argument);
}

// A tiny weight beside a huge one still counts as a sample (it is not
// flushed to zero), though it barely moves the mean.
TEST(WeightScale, TinyWeightBesideAHugeOneStillCounts) {
  RotationSet set = test::case3();
  set.weights = {DBL_MAX, DBL_MAX, DBL_TRUE_MIN};
  for (const MethodResult& r : average_all(all_ids(), set)) {
    if (r.status == Status::failed) continue;
    EXPECT_GT(r.residual.max, 1.0) << r.id;  // the third sample is pi away from the first two
  }
}

// Eq. 19 at exactly pi: the rotation vector is +-pi axis, and q, -q (w = +0 or
// -0) must not pick different ones.
TEST(RvaAtPi, CopiesOfOneHalfTurnAverageToIt) {
  const Vec3 axes[] = {{0, 0, 1}, {1, 0, 0}, {0.6, -0.8, 0}, {-0.48, 0.6, 0.64}};
  for (const Vec3& axis : axes) {
    RotationSet set;
    const Quat q(0.0, axis.x(), axis.y(), axis.z());
    set.rotations = {q, Quat(-q.coeffs()), q, Quat(-0.0, -axis.x(), -axis.y(), -axis.z())};
    for (const std::string& id : all_ids()) {
      const MethodResult r = average(id, set);
      ASSERT_EQ(r.status, Status::ok) << id << ": " << r.message;
      EXPECT_LT(geodesic_distance(r.rotation, q), 1e-12) << id;
      EXPECT_TRUE(r.warnings.empty()) << id << ": " << r.message;
    }
  }
}

TEST(RvaAtPi, MeanWithAHalfTurnAmongOthersIsAmbiguousAndSaysSo) {
  RotationSet set;
  set.rotations = {Quat(0, 0, 0, 1), quat_from_rotvec(Vec3(0, 0, 2.5)),
                   quat_from_rotvec(Vec3(0.1, 0, 2.4))};
  const MethodResult r = average("rva", set);
  ASSERT_EQ(r.status, Status::ok);
  EXPECT_TRUE(mentions(r, "ambiguous")) << r.message;
  EXPECT_NE(r.message.find("ambiguous"), std::string::npos);
  // The answer does not depend on the half-turn's quaternion sign.
  set.rotations[0].coeffs() *= -1.0;
  EXPECT_LT(geodesic_distance(average("rva", set).rotation, r.rotation), 1e-15);
  // Without the half turn there is no caveat.
  set.rotations[0] = quat_from_rotvec(Vec3(0, 0, 3.0));
  EXPECT_TRUE(average("rva", set).warnings.empty()) << average("rva", set).message;
}

TEST(TinySpread, GeodesicMedianConvergesAndItsCountMatchesItsMessage) {
  std::mt19937_64 rng(3);
  for (double spread : {1e-9, 1e-11, 1e-7}) {
    for (int trial = 0; trial < 20; ++trial) {
      const Quat mean = test::random_rotation(rng);
      RotationSet set = test::clustered(rng, mean, 5 + trial, spread);
      for (const std::string& id : all_ids()) {
        const MethodResult r = average(id, set);
        EXPECT_EQ(r.status, Status::ok) << id << " at spread " << spread << ": " << r.message;
        EXPECT_LT(geodesic_distance(r.rotation, mean), 10 * spread) << id;
        // Any iteration count a message quotes is the count reported, or
        // is said to be part of it.
        std::smatch m;
        const std::string msg = r.message;
        if (std::regex_search(msg, m, std::regex("after (\\d+) iterations"))) {
          EXPECT_TRUE(std::stoi(m[1]) == r.iterations ||
                      msg.find(std::to_string(r.iterations) + " iterations in all") !=
                          std::string::npos)
              << id << ": " << msg << " vs " << r.iterations;
        }
      }
    }
  }
}

// Rotations spread uniformly over SO(3) have no meaningful mean: every method
// says so, in its warnings and its message.
TEST(NoMeaningfulMean, UniformRotationsAreFlaggedByEveryMethod) {
  for (int seed = 1; seed <= 20; ++seed) {
    std::mt19937_64 rng(seed);
    RotationSet set;
    for (int i = 0; i < 1000; ++i) set.rotations.push_back(test::random_rotation(rng));
    for (const MethodResult& r : average_all(all_ids(), set)) {
      if (r.status == Status::failed) continue;
      EXPECT_TRUE(mentions(r, "nearly undefined") || mentions(r, "uniform over SO(3)"))
          << r.id << " seed " << seed << ": " << r.message;
      EXPECT_NE(r.message.find("SO(3)"), std::string::npos) << r.id;
    }
  }
}

TEST(NoMeaningfulMean, ClusteredRotationsAreNotFlagged) {
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 1 + trial % 40 + (trial % 7 == 0 ? 2000 : 0);
    const double sigma = trial % 3 == 0 ? 1e-6 : 0.02 * (1 + trial % 15);  // up to 0.3 rad
    const RotationSet set = test::clustered(rng, test::random_rotation(rng), n, sigma);
    for (const MethodResult& r : average_all(all_ids(), set)) {
      EXPECT_FALSE(mentions(r, "SO(3)"))
          << r.id << ", n " << n << ", sigma " << sigma << ": " << r.message;
    }
  }
}

TEST(NoMeaningfulMean, TwoOppositeHalfTurnsHaveNoMean) {
  RotationSet set;  // pi about x and pi about y: K has eigenvalues 1/2, 1/2, 0, 0
  set.rotations = {Quat(0, 1, 0, 0), Quat(0, 0, 1, 0)};
  for (const MethodResult& r : average_all(all_ids(), set)) {
    if (r.status == Status::failed) continue;
    EXPECT_TRUE(mentions(r, "the mean is undefined")) << r.id << ": " << r.message;
  }
}

}  // namespace
}  // namespace rotavg
