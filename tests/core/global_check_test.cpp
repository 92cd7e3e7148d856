// The global check of ri-m, ri-rv and ri-l1 on large sets screens its extra
// starts on a subsample (global_minimum.cpp). Repeating every sample k times
// leaves each cost a multiple of itself, so a small set (every start solved on
// every sample) and its k-fold copy (above the screening size) must reach
// the same minimum: outliers, two basins and a few far samples.
#include <gtest/gtest.h>

#include <random>

#include "rotavg/core/methods.hpp"
#include "test_sets.hpp"

namespace rotavg {
namespace {

constexpr int kCopies = 6;  // 3000 samples x 6 = 18000, above the 16384 screened

RotationSet repeated(const RotationSet& set, int copies) {
  RotationSet out;
  for (const Quat& q : set.rotations) {
    for (int c = 0; c < copies; ++c) out.rotations.push_back(q);
  }
  return out;
}

// `fraction` of `set`'s samples, chosen at random, replaced by rotations uniform over SO(3).
void replace_with_uniform(RotationSet& set, double fraction, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (Quat& q : set.rotations) {
    if (u(rng) < fraction) q = test::random_rotation(rng);
  }
}

std::vector<std::pair<std::string, RotationSet>> hard_sets() {
  std::mt19937_64 rng(2011);
  std::vector<std::pair<std::string, RotationSet>> sets;
  RotationSet outliers = test::clustered(rng, test::random_rotation(rng), 3000, 0.1);
  replace_with_uniform(outliers, 0.5, rng);
  sets.emplace_back("50% outliers", outliers);
  RotationSet far = test::clustered(rng, test::random_rotation(rng), 3000, 0.3);
  replace_with_uniform(far, 0.002, rng);
  sets.emplace_back("0.2% far samples", far);
  // Two clusters 150 deg apart, 55% and 45% of the samples: two basins.
  const Quat a = test::random_rotation(rng);
  const Quat b = a * quat_from_rotvec(Vec3(0, 0, to_radians(150)));
  RotationSet two = test::clustered(rng, a, 1650, 0.1);
  for (const Quat& q : test::clustered(rng, b, 1350, 0.1).rotations) two.rotations.push_back(q);
  sets.emplace_back("two basins", two);
  return sets;
}

TEST(GlobalCheck, ScreenedStartsReachTheMinimumEveryStartReaches) {
  for (const auto& [name, set] : hard_sets()) {
    const RotationSet big = repeated(set, kCopies);
    for (const char* id : {"ri-m", "ri-rv", "ri-l1"}) {
      const MethodResult small = average(id, set), large = average(id, big);
      ASSERT_EQ(small.status, Status::ok) << name << " " << id << ": " << small.message;
      ASSERT_EQ(large.status, Status::ok) << name << " " << id << ": " << large.message;
      EXPECT_LT(geodesic_distance(small.rotation, large.rotation), 1e-8) << name << " " << id;
      ASSERT_FALSE(large.warnings.empty()) << name << " " << id << ": not certified, and says so";
      EXPECT_NE(large.warnings.front().find("screened on 2048 of the 18000 samples"),
                std::string::npos)
          << large.warnings.front();
      EXPECT_EQ(small.warnings.front().find("screened"), std::string::npos);
    }
  }
}

// The method's own cost, computed here from its definition: sum d^2 (ri-m,
// ri-rv: Eq. 9 and 14 share their minimum) or sum d (ri-l1).
double cost(const std::string& id, const RotationSet& set, const Quat& at) {
  double sum = 0;
  for (const Quat& q : set.rotations) {
    const double d = geodesic_distance(at, q);
    sum += id == "ri-l1" ? d : d * d;
  }
  return sum;
}

TEST(GlobalCheck, NoSampleHasALowerCostThanTheAnswer) {
  // A global minimum is at most the cost at any point; the samples are 3000
  // points spread over every basin the data has.
  for (const auto& [name, set] : hard_sets()) {
    const RotationSet big = repeated(set, kCopies);
    for (const std::string id : {"ri-m", "ri-rv", "ri-l1"}) {
      const MethodResult r = average(id, big);
      ASSERT_EQ(r.status, Status::ok) << name << " " << id;
      const double at_answer = cost(id, set, r.rotation);
      for (std::size_t i = 0; i < set.size(); i += 10) {
        ASSERT_LE(at_answer, cost(id, set, set.rotations[i]) * (1 + 1e-12))
            << name << " " << id << ": sample " << i << " is lower";
      }
    }
  }
}

}  // namespace
}  // namespace rotavg
