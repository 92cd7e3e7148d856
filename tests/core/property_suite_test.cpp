// Invariance properties every averaging method must keep, run on a few hundred
// seeded random sets per property: spreads from 1e-9 rad to beyond pi/2,
// sizes from 1 to 10^5, weighted and not. In the manner of manif's
// common_tester: one suite, every method.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cfloat>
#include <cmath>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "rotavg/core/methods.hpp"
#include "test_sets.hpp"

namespace rotavg {
namespace {

constexpr int kSetsPerProperty = 300;
constexpr double kTolerance = 1e-12;  // radians

const std::vector<std::string>& all_ids() {
  static const std::vector<std::string> ids = parse_method_list("all");
  return ids;
}

struct Case {
  RotationSet set;
  std::string what;  // for failure messages: seed, size, spread
};

// Seeded: size mostly small, now and then 10^4 or 10^5; spread log-uniform
// in [1e-9, 2.5] rad per axis; a random mean; half the sets weighted.
Case random_case(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  static const int kSizes[] = {1, 2, 3, 4, 5, 7, 10, 20, 50, 100, 300, 1000};
  std::uniform_int_distribution<int> pick(0, int(std::size(kSizes)) - 1);
  int n = kSizes[pick(rng)];
  if (seed % 97 == 13) n = 10000;
  if (seed % 293 == 31) n = 100000;
  const double sigma = std::pow(10.0, std::uniform_real_distribution<double>(-9.0, 0.4)(rng));
  Case c;
  const Quat mean = test::random_rotation(rng);
  c.set = test::clustered(rng, mean, n, sigma);
  if (seed % 2) {
    std::uniform_real_distribution<double> u(0.1, 3.0);
    for (int i = 0; i < n; ++i) c.set.weights.push_back(u(rng));
  }
  std::ostringstream what;
  what << "seed " << seed << ", n " << n << ", sigma " << sigma << " rad, mean angle "
       << rotation_angle(mean) << (c.set.weighted() ? ", weighted" : "");
  c.what = what.str();
  return c;
}

bool certified(const MethodResult& r) {
  return r.message.find("not certified") == std::string::npos;
}

// Both results say the same, and, where there is a rotation, the same one.
// Iterative methods started elsewhere may reach another local minimum where
// the global one is not certified: then only their status is compared.
// Counts the rotations compared, so that no property passes vacuously.
int compared = 0;

void expect_same(const MethodResult& a, const MethodResult& b, const std::string& what,
                 double tolerance = kTolerance, bool same_caveats = true) {
  EXPECT_EQ(a.status, b.status) << a.id << ", " << what << "\n" << a.message << "\n" << b.message;
  if (a.status == Status::failed || b.status == Status::failed) return;
  if (!certified(a) || !certified(b)) return;
  ++compared;
  EXPECT_LT(geodesic_distance(a.rotation, b.rotation), tolerance) << a.id << ", " << what << "\n"
                                                                  << a.message;
  if (same_caveats) {
    EXPECT_EQ(a.warnings.size(), b.warnings.size()) << a.id << ", " << what;
  }
}

// Never `ok` with a non-finite or non-unit rotation or residual.
void expect_honest(const MethodResult& r, const std::string& what) {
  if (r.status == Status::failed) {
    EXPECT_FALSE(r.message.empty()) << r.id << ", " << what;
    return;
  }
  EXPECT_TRUE(r.rotation.coeffs().allFinite()) << r.id << ", " << what;
  EXPECT_NEAR(r.rotation.norm(), 1.0, 1e-12) << r.id << ", " << what;
  EXPECT_TRUE(std::isfinite(r.residual.rms) && std::isfinite(r.residual.median) &&
              std::isfinite(r.residual.max))
      << r.id << ", " << what;
  EXPECT_LE(r.residual.median, r.residual.max + 1e-15) << r.id << ", " << what;
}

std::vector<MethodResult> run_all(const RotationSet& set) { return average_all(all_ids(), set); }

TEST(PropertySuite, NeverOkWithANonFiniteOrNonUnitResult) {
  for (int s = 0; s < kSetsPerProperty; ++s) {
    const Case c = random_case(1000 + s);
    for (const MethodResult& r : run_all(c.set)) expect_honest(r, c.what);
  }
}

// Every scale a double can hold: from weights near the smallest normal double
// to weights whose sum would overflow.
TEST(PropertySuite, InvariantToWeightScale) {
  compared = 0;
  const double kScales[] = {1e-300, 1e-160, 0x1p-600, 1e-20,        3.7,
                            1e20,   1e154,  1e300,    DBL_MAX / 3.0};
  for (int s = 0; s < kSetsPerProperty; ++s) {
    Case c = random_case(2000 + s);
    if (!c.set.weighted()) c.set.weights.assign(c.set.size(), 1.0);
    const std::vector<MethodResult> base = run_all(c.set);
    const double scale = kScales[s % std::size(kScales)];
    RotationSet scaled = c.set;
    for (double& w : scaled.weights) w *= scale;
    const std::vector<MethodResult> got = run_all(scaled);
    for (std::size_t m = 0; m < base.size(); ++m) {
      const std::string what = c.what + ", weights scaled by " + std::to_string(scale);
      expect_honest(got[m], what);
      expect_same(base[m], got[m], what);
      if (got[m].status != Status::failed) {
        EXPECT_NEAR(got[m].residual.rms, base[m].residual.rms, 1e-12) << got[m].id << what;
      }
    }
  }
  // Most comparisons are made (failures and uncertified minima are skipped).
  EXPECT_GT(compared, kSetsPerProperty * 7 / 2) << compared;
}

TEST(PropertySuite, UnitWeightsEqualNoWeights) {
  compared = 0;
  for (int s = 0; s < kSetsPerProperty; s += 3) {
    Case c = random_case(2500 + 2 * s);  // even seeds: unweighted
    const std::vector<MethodResult> base = run_all(c.set);
    c.set.weights.assign(c.set.size(), 0.25);
    const std::vector<MethodResult> got = run_all(c.set);
    for (std::size_t m = 0; m < base.size(); ++m) expect_same(base[m], got[m], c.what);
  }
  // Most comparisons are made (failures and uncertified minima are skipped).
  EXPECT_GT(compared, kSetsPerProperty * 7 / 2 / 3) << compared;
}

TEST(PropertySuite, InvariantToQuaternionSigns) {
  compared = 0;
  for (int s = 0; s < kSetsPerProperty; ++s) {
    const Case c = random_case(3000 + s);
    const std::vector<MethodResult> base = run_all(c.set);
    RotationSet flipped = c.set;
    std::mt19937_64 rng(s);
    for (Quat& q : flipped.rotations)
      if (rng() % 2) q.coeffs() *= -1.0;
    const std::vector<MethodResult> got = run_all(flipped);
    for (std::size_t m = 0; m < base.size(); ++m) expect_same(base[m], got[m], c.what);
  }
  // Most comparisons are made (failures and uncertified minima are skipped).
  EXPECT_GT(compared, kSetsPerProperty * 7 / 2) << compared;
}

TEST(PropertySuite, InvariantToSampleOrder) {
  compared = 0;
  for (int s = 0; s < kSetsPerProperty; ++s) {
    const Case c = random_case(4000 + s);
    const std::vector<MethodResult> base = run_all(c.set);
    std::vector<std::size_t> order(c.set.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::shuffle(order.begin(), order.end(), std::mt19937_64(s));
    RotationSet shuffled;
    for (std::size_t i : order) {
      shuffled.rotations.push_back(c.set.rotations[i]);
      if (c.set.weighted()) shuffled.weights.push_back(c.set.weights[i]);
    }
    const std::vector<MethodResult> got = run_all(shuffled);
    for (std::size_t m = 0; m < base.size(); ++m) expect_same(base[m], got[m], c.what);
  }
  // Most comparisons are made (failures and uncertified minima are skipped).
  EXPECT_GT(compared, kSetsPerProperty * 7 / 2) << compared;
}

TEST(PropertySuite, DuplicateSampleEqualsDoubledWeight) {
  compared = 0;
  for (int s = 0; s < kSetsPerProperty; ++s) {
    const Case c = random_case(5000 + s);
    const std::size_t k = static_cast<std::size_t>(s) % c.set.size();
    RotationSet doubled = c.set;
    if (!doubled.weighted()) doubled.weights.assign(doubled.size(), 1.0);
    RotationSet duplicated = doubled;
    doubled.weights[k] *= 2.0;
    duplicated.rotations.push_back(c.set.rotations[k]);
    duplicated.weights.push_back(duplicated.weights[k]);
    const std::vector<MethodResult> a = run_all(doubled);
    const std::vector<MethodResult> b = run_all(duplicated);
    // The spread check counts samples (Kish's effective size), and a
    // duplicate is two samples: only the means must agree.
    for (std::size_t m = 0; m < a.size(); ++m) expect_same(a[m], b[m], c.what, kTolerance, false);
  }
  // Most comparisons are made (failures and uncertified minima are skipped).
  EXPECT_GT(compared, kSetsPerProperty * 7 / 2) << compared;
}

// The bi-invariant methods (Section 2 of the paper, and the geodesic median,
// whose distance is bi-invariant): mean(P R_i Q) = P mean(R_i) Q. qaa is too,
// up to its hemisphere choice, which follows the samples.
TEST(PropertySuite, BiInvariantMethodsAreLeftAndRightInvariant) {
  compared = 0;
  for (int s = 0; s < kSetsPerProperty; ++s) {
    const Case c = random_case(6000 + s);
    std::mt19937_64 rng(s);
    const Quat p = test::random_rotation(rng), q = test::random_rotation(rng);
    RotationSet moved = c.set;
    for (Quat& r : moved.rotations) r = p * r * q;
    const std::vector<MethodResult> base = run_all(c.set);
    const std::vector<MethodResult> got = run_all(moved);
    for (std::size_t m = 0; m < base.size(); ++m) {
      if (base[m].id == "rva") continue;
      MethodResult expected = base[m];
      expected.rotation = p * base[m].rotation * q;
      // ri-* start from rva, which moves differently: where the minimum is
      // not certified they may settle elsewhere (expect_same allows that).
      // The moved samples are rounded, and the iterations stop at steps of
      // 1e-13 rad: the means agree to 1e-11.
      expect_same(expected, got[m], c.what, 1e-11);
    }
  }
  // Most comparisons are made (failures and uncertified minima are skipped).
  EXPECT_GT(compared, kSetsPerProperty * 7 / 2) << compared;
}

// rva is not bi-invariant (the paper, Eq. 21), but log(P R P^T) = P log(R) P^T:
// it is invariant under a change of both frames by the same rotation.
TEST(PropertySuite, RotationVectorMeanIsConjugationInvariantOnly) {
  int not_left_invariant = 0;
  for (int s = 0; s < kSetsPerProperty; ++s) {
    const Case c = random_case(7000 + s);
    std::mt19937_64 rng(s);
    const Quat p = test::random_rotation(rng);
    RotationSet conjugated = c.set, left = c.set;
    for (Quat& r : conjugated.rotations) r = p * r * p.conjugate();
    for (Quat& r : left.rotations) r = p * r;
    const MethodResult base = average("rva", c.set);
    MethodResult expected = base;
    expected.rotation = p * base.rotation * p.conjugate();
    expect_same(expected, average("rva", conjugated), c.what, 1e-11);
    not_left_invariant +=
        geodesic_distance(p * base.rotation, average("rva", left).rotation) > 1e-6;
  }
  EXPECT_GT(not_left_invariant, kSetsPerProperty / 4);  // the property is real, not vacuous
}

// Every sum is cut into fixed blocks added in a fixed tree (parallel_sum.hpp):
// the thread count must not change a single bit of any result.
TEST(PropertySuite, ResultsAreTheSameBitsForAnyThreadCount) {
  const int saved = omp_get_max_threads();
  // 10^3 (below the parallel threshold: one block), 10^5, 2*10^5 weighted, 10^6,
  // and 4*10^4 with a third uniform outliers (not certified: the global check
  // screens its starts on a subsample, side by side on the threads).
  const int sizes[] = {0, 1000, 100000, 200000, 1000000, 40000};
  for (std::uint64_t seed : {1u, 2u, 3u, 4u, 5u}) {
    std::mt19937_64 rng(seed);
    RotationSet set =
        test::clustered(rng, test::random_rotation(rng), sizes[seed], seed == 4 ? 0.1 : 0.25);
    if (seed == 3) {
      std::uniform_real_distribution<double> u(0.1, 3.0);
      for (std::size_t i = 0; i < set.size(); ++i) set.weights.push_back(u(rng));
    }
    if (seed == 5) {
      for (std::size_t i = 0; i < set.size(); i += 3) set.rotations[i] = test::random_rotation(rng);
    }
    omp_set_num_threads(1);
    const std::vector<MethodResult> one = run_all(set);
    if (seed == 5) {  // the screening ran
      int screened = 0;
      for (const MethodResult& r : one)
        for (const std::string& w : r.warnings)
          screened += w.find("screened on") != std::string::npos;
      EXPECT_GE(screened, 3);
    }
    for (int threads : {2, 3, 8}) {
      omp_set_num_threads(threads);
      const std::vector<MethodResult> got = run_all(set);
      for (std::size_t m = 0; m < one.size(); ++m) {
        EXPECT_EQ(got[m].status, one[m].status) << got[m].id << ", " << threads << " threads";
        EXPECT_EQ(got[m].rotation.coeffs(), one[m].rotation.coeffs())
            << got[m].id << ", " << threads << " threads";
        EXPECT_EQ(got[m].residual.rms, one[m].residual.rms) << got[m].id;
        EXPECT_EQ(got[m].iterations, one[m].iterations) << got[m].id;
      }
    }
  }
  omp_set_num_threads(saved);
}

}  // namespace
}  // namespace rotavg
