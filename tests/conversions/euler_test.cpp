// Euler angles: all 12 sequences, intrinsic and extrinsic, against an independent
// product of elementary rotation matrices, SciPy's output ranges and gimbal lock.
#include "rotavg/core/euler.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "test_helpers.hpp"

namespace rotavg {
namespace {

using rotavg::kPi;

constexpr double kTol = 1e-12;

std::vector<std::string> all_sequences() {
  std::vector<std::string> out;
  for (char a : std::string("xyz"))
    for (char b : std::string("xyz"))
      for (char c : std::string("xyz"))
        if (a != b && b != c) {
          const std::string s{a, b, c};
          out.push_back(s);
          out.push_back({char(s[0] - 'a' + 'A'), char(s[1] - 'a' + 'A'), char(s[2] - 'a' + 'A')});
        }
  return out;
}

bool is_proper(const EulerSequence& s) { return s.axes[0] == s.axes[2]; }

// Intrinsic XYZ = Rx Ry Rz (body axes); extrinsic xyz = Rz Ry Rx (lab axes).
Mat3 reference_matrix(const Vec3& a, const EulerSequence& s) {
  const Mat3 m0 = test::elementary_matrix(s.axes[0], a[0]);
  const Mat3 m1 = test::elementary_matrix(s.axes[1], a[1]);
  const Mat3 m2 = test::elementary_matrix(s.axes[2], a[2]);
  return s.intrinsic ? Mat3(m0 * m1 * m2) : Mat3(m2 * m1 * m0);
}

// The two middle angles where the first and third axes line up.
std::vector<double> singular_middles(const EulerSequence& s) {
  return is_proper(s) ? std::vector<double>{0.0, kPi} : std::vector<double>{-kPi / 2, kPi / 2};
}

void expect_in_scipy_ranges(const Vec3& e, const EulerSequence& s) {
  ASSERT_TRUE(e.allFinite());
  EXPECT_LE(std::abs(e[0]), kPi);
  EXPECT_LE(std::abs(e[2]), kPi);
  if (is_proper(s)) {
    EXPECT_GE(e[1], 0.0);
    EXPECT_LE(e[1], kPi);
  } else {
    EXPECT_LE(std::abs(e[1]), kPi / 2);
  }
}

TEST(EulerSequence, ParsesAllTwentyFour) {
  const auto seqs = all_sequences();
  ASSERT_EQ(seqs.size(), 24u);
  for (const std::string& text : seqs) {
    const auto s = parse_euler_sequence(text);
    ASSERT_TRUE(s.has_value()) << text;
    EXPECT_EQ(s->intrinsic, std::isupper(static_cast<unsigned char>(text[0])) != 0);
    for (int n = 0; n < 3; ++n) EXPECT_EQ(s->axes[n], std::tolower(text[n]) - 'x');
    EXPECT_EQ(to_string(*s), text);
  }
}

TEST(EulerSequence, RejectsBadText) {
  for (const char* bad :
       {"", "x", "xy", "xyzx", "XyZ", "xYz", "xxy", "XYY", "zzz", "abc", "x-y", "XZx", "123"})
    EXPECT_FALSE(parse_euler_sequence(bad).has_value()) << bad;
}

TEST(Euler, RejectsHandMadeBadSequences) {
  for (const EulerSequence& bad :
       {EulerSequence{{0, 0, 1}, true}, EulerSequence{{0, 1, 1}, false},
        EulerSequence{{0, 3, 1}, false}, EulerSequence{{-1, 1, 0}, true}}) {
    EXPECT_THROW(quat_from_euler(Vec3(0.1, 0.2, 0.3), bad), std::invalid_argument);
    EXPECT_THROW(euler_from_quat(Quat::Identity(), bad), std::invalid_argument);
  }
}

TEST(Euler, MatchesElementaryProductsAndRoundTrips) {
  std::mt19937_64 rng(11);
  for (const std::string& text : all_sequences()) {
    const EulerSequence s = *parse_euler_sequence(text);
    const double lo = is_proper(s) ? 0.0 : -kPi / 2, hi = is_proper(s) ? kPi : kPi / 2;
    // Stay 1e-3 away from the range ends, where angles are not unique.
    std::uniform_real_distribution<double> outer(-kPi + 1e-3, kPi - 1e-3);
    std::uniform_real_distribution<double> middle(lo + 1e-3, hi - 1e-3);
    for (int k = 0; k < 500; ++k) {
      const Vec3 a(outer(rng), middle(rng), outer(rng));
      const Quat q = quat_from_euler(a, s);
      EXPECT_NEAR(q.norm(), 1.0, kTol);
      EXPECT_LE((matrix_from_quat(q) - reference_matrix(a, s)).cwiseAbs().maxCoeff(), kTol) << text;
      const Vec3 back = euler_from_quat(q, s);
      expect_in_scipy_ranges(back, s);
      EXPECT_LE((back - a).cwiseAbs().maxCoeff(), kTol) << text << " " << a.transpose();
      // Either quaternion sign gives the same angles.
      EXPECT_LE((euler_from_quat(Quat(-q.coeffs()), s) - a).cwiseAbs().maxCoeff(), kTol);
    }
  }
}

TEST(Euler, AnyRotationRoundTripsInRange) {
  std::mt19937_64 rng(12);
  for (const std::string& text : all_sequences()) {
    const EulerSequence s = *parse_euler_sequence(text);
    for (int k = 0; k < 300; ++k) {
      const Vec3 axis = test::random_unit(rng);
      const double angle = k < 20 ? test::test_angles()[k % test::test_angles().size()]
                                  : std::uniform_real_distribution<double>(0, kPi)(rng);
      const Quat q = quat_from_axis_angle(axis, angle);
      const Vec3 e = euler_from_quat(q, s);
      expect_in_scipy_ranges(e, s);
      EXPECT_LE(test::quat_distance(quat_from_euler(e, s), q), kTol) << text;
    }
  }
}

TEST(Euler, GimbalLockSetsThirdAngleToZero) {
  std::mt19937_64 rng(13);
  std::uniform_real_distribution<double> outer(-kPi, kPi);
  for (const std::string& text : all_sequences()) {
    const EulerSequence s = *parse_euler_sequence(text);
    for (double mid : singular_middles(s)) {
      for (int k = 0; k < 50; ++k) {
        const Vec3 a(outer(rng), mid, outer(rng));
        const Quat q = quat_from_euler(a, s);
        const Vec3 e = euler_from_quat(q, s);
        expect_in_scipy_ranges(e, s);
        EXPECT_EQ(e[2], 0.0) << text;
        EXPECT_NEAR(e[1], mid, 1e-7) << text;
        EXPECT_LE(test::quat_distance(quat_from_euler(e, s), q), kTol) << text;
        EXPECT_LE((reference_matrix(e, s) - matrix_from_quat(q)).cwiseAbs().maxCoeff(), kTol);
      }
    }
  }
}

TEST(Euler, NearGimbalLockKeepsTheRotation) {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> outer(-kPi, kPi);
  for (const std::string& text : all_sequences()) {
    const EulerSequence s = *parse_euler_sequence(text);
    for (double mid : singular_middles(s)) {
      for (double off : {1e-15, 1e-12, 1e-9, 1e-6}) {
        // Step into the valid range from the singular value.
        const double m = mid + (mid > 0 ? -off : off);
        const Quat q = quat_from_euler(Vec3(outer(rng), m, outer(rng)), s);
        const Vec3 e = euler_from_quat(q, s);
        expect_in_scipy_ranges(e, s);
        EXPECT_LE(test::quat_distance(quat_from_euler(e, s), q), kTol) << text << " " << off;
      }
    }
  }
}

// Values printed by SciPy 1.10.1 (Rotation.from_euler(...).as_quat() and
// Rotation.from_rotvec([0.3, -1.1, 2.0]).as_euler(seq)): pins the convention.
TEST(Euler, AgreesWithScipy) {
  struct Case {
    const char* seq;
    Vec3 angles;
    Quat quat;  // w, x, y, z
    Vec3 euler_of_rotvec;
  };
  const Case cases[] = {
      {"XYZ",
       {0.1, 0.2, 0.3},
       Quat(0.98185617286608085, 0.064071347706071161, 0.09115754934299071, 0.15343930202422257),
       {0.92818401541972806, -0.16757736975837734, 2.276616962223879}},
      {"zyx",
       {-2.5, 1.2, 3.0},
       Quat(0.55290387243444938, 0.22169124266766835, 0.79386316322960326, 0.12219483965595079),
       {2.276616962223879, -0.16757736975837734, 0.92818401541972806}},
      {"ZXZ",
       {1.0, 2.0, -0.5},
       Quat(0.52350561563454479, 0.61569495306422983, 0.57357923868006844, 0.13367292966612598),
       {-0.2082503803063511, 0.93863011477092806, 2.4008381749815917}},
      {"xzx",
       {2.9, 0.4, -3.0},
       Quat(0.9788417498233436, -0.048982913390461902, 0.037831139919439219, -0.19503411970974019),
       {-0.21871284571604327, 2.264737751834498, 0.78697357613967855}},
      {"YXY",
       {-1, 3, 1},
       Quat(0.070737201667702906, 0.53894884135407983, -3.4694469519536142e-18,
            0.83936308871865328),
       {-2.2414727161011609, 1.8620060806136534, 0.60234004226963778}},
      {"zxy",
       {0.5, -1.4, 2.2},
       Quat(0.19410183602326386, -0.11449169901157535, 0.73273772770629753, 0.64211490444129438),
       {2.0573932270869002, 0.90969887374063196, -0.27511646407799378}},
  };
  const Quat r = quat_from_rotvec(Vec3(0.3, -1.1, 2.0));
  for (const Case& c : cases) {
    const EulerSequence s = *parse_euler_sequence(c.seq);
    EXPECT_LE(test::quat_distance(quat_from_euler(c.angles, s), c.quat), 1e-14) << c.seq;
    EXPECT_LE((euler_from_quat(r, s) - c.euler_of_rotvec).cwiseAbs().maxCoeff(), 1e-13) << c.seq;
  }
}

}  // namespace
}  // namespace rotavg
