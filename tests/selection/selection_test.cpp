// select_samples: every kind of choice, checked against a direct reading of
// its definition (twist_angle for the angle, set.time for time ranges).
#include "rotavg/core/selection.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>

#include "rotavg/core/angles.hpp"
#include "rotavg/core/methods.hpp"

namespace rotavg {
namespace {

RotationSet random_set(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  RotationSet s;
  for (std::size_t i = 0; i < n; ++i)
    s.rotations.push_back(Quat(g(rng), g(rng), g(rng), g(rng)).normalized());
  return s;
}

// n rotations about `axis`, angle i*step - offset: known signs.
RotationSet about_axis(const Vec3& axis, int n, double step, double offset) {
  RotationSet s;
  for (int i = 0; i < n; ++i) s.rotations.push_back(quat_from_axis_angle(axis, i * step - offset));
  return s;
}

std::string message_of(const RotationSet& set, const SampleSelection& sel) {
  try {
    select_samples(set, sel);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "no std::invalid_argument";
  return "";
}

SampleSelection by_angle(const Vec3& axis, AngleSign sign) {
  SampleSelection s;
  s.angle = AngleAbout{axis.normalized(), "", sign};
  return s;
}

TEST(Selection, NothingChosenKeepsEverySample) {
  const RotationSet set = random_set(5, 1);
  const SelectionResult r = select_samples(set, {});
  EXPECT_EQ(r.index, (std::vector<std::size_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(r.description, "all samples");
  EXPECT_FALSE(SampleSelection{}.active());
}

TEST(Selection, RowsKeepWeightsLabelsAndTimes) {
  RotationSet set = random_set(10, 2);
  for (int i = 0; i < 10; ++i) {
    set.weights.push_back(i + 1.0);
    set.labels.push_back("s" + std::to_string(i));
    set.times.push_back(0.5 * i);
  }
  SampleSelection sel;
  sel.rows = RowRange{2, 5};
  const SelectionResult r = select_samples(set, sel);
  EXPECT_EQ(r.index, (std::vector<std::size_t>{2, 3, 4}));
  EXPECT_EQ(r.subset.weights, (std::vector<double>{3, 4, 5}));
  EXPECT_EQ(r.subset.labels, (std::vector<std::string>{"s2", "s3", "s4"}));
  EXPECT_EQ(r.subset.times, (std::vector<double>{1.0, 1.5, 2.0}));
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_EQ(r.subset.rotations[k].coeffs(), set.rotations[k + 2].coeffs());
  EXPECT_EQ(r.description, "rows 2:5");
  sel.rows = RowRange{7, std::nullopt};
  EXPECT_EQ(select_samples(set, sel).index, (std::vector<std::size_t>{7, 8, 9}));
}

TEST(Selection, RowsPastTheEndAreRefused) {
  const RotationSet set = random_set(10, 3);
  SampleSelection sel;
  sel.rows = RowRange{0, 11};
  EXPECT_EQ(message_of(set, sel),
            "--rows 0:11: past the end (the set has 10 samples: the end can be at most 10)");
  sel.rows = RowRange{10, std::nullopt};
  EXPECT_EQ(message_of(set, sel), "--rows 10:: past the end (the set has 10 samples, rows 0 to 9)");
  sel.rows = RowRange{0, 10};  // the end itself is fine
  EXPECT_EQ(select_samples(set, sel).index.size(), 10u);
}

TEST(Selection, TimeRangesAreInclusive) {
  RotationSet set = random_set(6, 4);
  set.times = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5};
  SampleSelection sel;
  sel.time = TimeRange{0.1, 0.3};
  EXPECT_EQ(select_samples(set, sel).index, (std::vector<std::size_t>{1, 2, 3}));
  sel.time = TimeRange{0.35, std::numeric_limits<double>::infinity()};
  EXPECT_EQ(select_samples(set, sel).index, (std::vector<std::size_t>{4, 5}));
  EXPECT_EQ(select_samples(set, sel).description, "time from 0.35 s");
}

TEST(Selection, TimeRangesUseTheIndexWithoutTimes) {
  const RotationSet set = random_set(6, 5);
  SampleSelection sel;
  sel.time = TimeRange{2, 4};
  const SelectionResult r = select_samples(set, sel);
  EXPECT_EQ(r.index, (std::vector<std::size_t>{2, 3, 4}));
  EXPECT_EQ(r.description, "index 2 to 4 (the set has no times)");
}

TEST(Selection, RowsAndTimeCombine) {
  RotationSet set = random_set(10, 6);
  for (int i = 0; i < 10; ++i) set.times.push_back(10.0 - i);  // times need not increase
  SampleSelection sel;
  sel.rows = RowRange{0, 5};
  sel.time = TimeRange{7, 100};
  EXPECT_EQ(select_samples(set, sel).index, (std::vector<std::size_t>{0, 1, 2, 3}));
}

TEST(Selection, PositiveAndNegativePartitionTheSetMinusZeros) {
  const Vec3 axis = Vec3(0.6, -0.8, 0.0).normalized();
  RotationSet set = random_set(2000, 7);
  set.rotations.push_back(Quat::Identity());                          // angle 0
  set.rotations.push_back(quat_from_axis_angle(axis, kPi));           // w = 0: angle pi, positive
  set.rotations.push_back(Quat(0, -axis.x(), -axis.y(), -axis.z()));  // the same as -q
  set.rotations.push_back(quat_from_axis_angle(Vec3(0, 0, 1), 1.0));  // a swing only: angle 0
  for (std::size_t i = 0; i < 1000; ++i)  // q and -q: the same rotation, the same sign
    set.rotations.push_back(Quat(-set.rotations[i].coeffs()));
  const SelectionResult pos = select_samples(set, by_angle(axis, AngleSign::positive));
  const SelectionResult neg = select_samples(set, by_angle(axis, AngleSign::negative));
  std::size_t zeros = 0;
  for (std::size_t i = 0; i < set.size(); ++i) {
    const double a = twist_angle(set.rotations[i], axis);  // the definition
    const bool in_pos = std::binary_search(pos.index.begin(), pos.index.end(), i);
    const bool in_neg = std::binary_search(neg.index.begin(), neg.index.end(), i);
    EXPECT_EQ(in_pos, a > 0) << i << " angle " << a;
    EXPECT_EQ(in_neg, a < 0) << i << " angle " << a;
    zeros += a == 0;
  }
  EXPECT_EQ(zeros, 2u);
  EXPECT_EQ(pos.index.size() + neg.index.size() + zeros, set.size());
  EXPECT_GT(pos.index.size(), 900u);  // random rotations: about half each way
  EXPECT_GT(neg.index.size(), 900u);
}

TEST(Selection, APureRotationAboutTheAxisHasItsSignedAngle) {
  const Vec3 axis(0, 0, 1);
  const RotationSet set = about_axis(axis, 9, 0.25, 1.0);  // -1, -0.75, ..., 1
  EXPECT_EQ(select_samples(set, by_angle(axis, AngleSign::positive)).index,
            (std::vector<std::size_t>{5, 6, 7, 8}));
  EXPECT_EQ(select_samples(set, by_angle(axis, AngleSign::negative)).index,
            (std::vector<std::size_t>{0, 1, 2, 3}));
  EXPECT_EQ(select_samples(set, by_angle(-axis, AngleSign::positive)).index,
            (std::vector<std::size_t>{0, 1, 2, 3}));
}

TEST(Selection, AMethodsAxisIsTheAxisOfItsAverage) {
  // Angles -0.2 ... 0.6 about a: every mean is a positive rotation about a.
  const Vec3 a = Vec3(0.06137, -0.99338, -0.09713).normalized();
  const RotationSet set = about_axis(a, 9, 0.1, 0.2);
  SampleSelection sel;
  sel.angle = AngleAbout{std::nullopt, "ri-rv", AngleSign::positive};
  // The mean of all nine (0.2 rad, +-0.21 at 95%) is the identity within its interval: its
  // axis is undefined, and the selection says to use hinge-axis (issue 29).
  EXPECT_NE(message_of(set, sel).find("its axis is undefined; use hinge-axis"), std::string::npos)
      << message_of(set, sel);
  sel.angle = AngleAbout{std::nullopt, "hinge-axis", AngleSign::positive};
  const SelectionResult hinge = select_samples(set, sel);
  ASSERT_TRUE(hinge.axis);
  EXPECT_NEAR(std::abs(hinge.axis->dot(a)), 1.0, 1e-9);
  // Rows 3:9 (0.1 ... 0.6 rad): a mean that stands out, about a.
  sel.angle = AngleAbout{std::nullopt, "ri-rv", AngleSign::positive};
  sel.rows = RowRange{3, 9};
  const SelectionResult r = select_samples(set, sel);
  ASSERT_TRUE(r.axis);
  EXPECT_NEAR((*r.axis - a).norm(), 0.0, 1e-9);
  EXPECT_EQ(r.index, (std::vector<std::size_t>{3, 4, 5, 6, 7, 8}));
  EXPECT_NE(r.description.find("(the ri-rv average's axis)"), std::string::npos) << r.description;
  sel.rows.reset();
  // Over rows 0:3 alone (angles -0.2, -0.1, 0) the average turns the other way:
  // its axis is -a, about which rows 0 and 1 are positive.
  sel.rows = RowRange{0, 3};
  const SelectionResult part = select_samples(set, sel);
  EXPECT_NEAR((*part.axis + a).norm(), 0.0, 1e-9);
  EXPECT_EQ(part.index, (std::vector<std::size_t>{0, 1}));
}

TEST(Selection, AMethodAverageAtTheIdentityHasNoAxis) {
  RotationSet set;
  set.rotations = {Quat::Identity(), Quat::Identity()};
  SampleSelection sel;
  sel.angle = AngleAbout{std::nullopt, "eu-svd", AngleSign::positive};
  EXPECT_NE(message_of(set, sel).find("--angle-about eu-svd: the average is the identity"),
            std::string::npos);
}

TEST(Selection, InvertKeepsTheComplement) {
  const RotationSet set = random_set(6, 8);
  SampleSelection sel;
  sel.rows = RowRange{1, 3};
  sel.invert = true;
  const SelectionResult r = select_samples(set, sel);
  EXPECT_EQ(r.index, (std::vector<std::size_t>{0, 3, 4, 5}));
  EXPECT_EQ(r.description, "all but rows 1:3");
  // The inverse of a positive half is the negative half and the zeros.
  const Vec3 z(0, 0, 1);
  const RotationSet line = about_axis(z, 5, 0.5, 1.0);  // -1, -0.5, 0, 0.5, 1
  SampleSelection pos = by_angle(z, AngleSign::positive);
  pos.invert = true;
  EXPECT_EQ(select_samples(line, pos).index, (std::vector<std::size_t>{0, 1, 2}));
}

TEST(Selection, ExcludedSamplesStayOutEvenInverted) {
  const RotationSet set = random_set(6, 9);
  SampleSelection sel;
  sel.excluded = {false, true, false, false, true, false};
  EXPECT_EQ(select_samples(set, sel).index, (std::vector<std::size_t>{0, 2, 3, 5}));
  sel.rows = RowRange{0, 3};
  sel.invert = true;
  EXPECT_EQ(select_samples(set, sel).index, (std::vector<std::size_t>{3, 5}));
  sel.excluded.resize(5);
  EXPECT_EQ(message_of(set, sel), "the exclusion mask has 5 flags for 6 samples");
}

TEST(Selection, AnEmptySelectionIsAnError) {
  RotationSet set = random_set(4, 10);
  set.times = {0, 1, 2, 3};
  SampleSelection sel;
  sel.time = TimeRange{5, 6};
  EXPECT_EQ(message_of(set, sel),
            "the selection keeps no sample of 4 (time 5 s to 6 s): nothing to average");
  SampleSelection all_inverted;
  all_inverted.invert = true;
  EXPECT_NE(message_of(set, all_inverted).find("keeps no sample"), std::string::npos);
}

// A million samples: the count kept is right (its speed is a benchmark's
// business, not a unit test's: sanitizer builds run it ten times slower).
TEST(Selection, AMillionSamplesInOnePass) {
  RotationSet set = random_set(1000000, 11);
  set.times.resize(set.size());
  for (std::size_t i = 0; i < set.size(); ++i) set.times[i] = 0.002 * double(i);
  SampleSelection sel = by_angle(Vec3(0, -1, 0), AngleSign::positive);
  sel.time = TimeRange{100, 1900};
  const std::size_t kept = select_samples(set, sel).index.size();
  EXPECT_NEAR(double(kept), 450000.0, 3000.0);  // 90 % of the times, half of the angles
}

}  // namespace
}  // namespace rotavg
