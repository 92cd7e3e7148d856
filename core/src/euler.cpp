// Euler angles <-> quaternion. The inverse uses the quaternion method of
// Bernardes & Viollet (PLoS ONE 2022), which SciPy also follows: it is exact
// at every angle and needs no matrix.
#include "rotavg/core/euler.hpp"

#include <cmath>
#include <stdexcept>

#include "rotavg/core/angles.hpp"

namespace rotavg {
namespace {

// Middle angle this close to its singular value counts as gimbal lock. The
// snapped rotation then differs from the input by at most about this angle.
constexpr double kGimbalEps = 1e-12;

Quat elementary(int axis, double angle) {
  Vec3 v = Vec3::Zero();
  v[axis] = std::sin(0.5 * angle);
  return Quat(std::cos(0.5 * angle), v.x(), v.y(), v.z());
}

// EulerSequence is a plain struct: reject hand-made ones parse_euler_sequence
// would not return, before they index out of range.
void check(const EulerSequence& s) {
  for (int a : s.axes)
    if (a < 0 || a > 2) throw std::invalid_argument("Euler sequence axis out of range");
  if (s.axes[0] == s.axes[1] || s.axes[1] == s.axes[2])
    throw std::invalid_argument("Euler sequence repeats an axis in adjacent positions");
}

double wrap_pi(double a) {
  if (a < -kPi) return a + 2.0 * kPi;
  if (a > kPi) return a - 2.0 * kPi;
  return a;
}

}  // namespace

std::optional<EulerSequence> parse_euler_sequence(std::string_view text) {
  if (text.size() != 3) return std::nullopt;
  EulerSequence seq;
  int upper = 0;
  for (int n = 0; n < 3; ++n) {
    const char c = text[n];
    if (c >= 'X' && c <= 'Z') {
      seq.axes[n] = c - 'X';
      ++upper;
    } else if (c >= 'x' && c <= 'z') {
      seq.axes[n] = c - 'x';
    } else {
      return std::nullopt;
    }
  }
  if (upper != 0 && upper != 3) return std::nullopt;
  if (seq.axes[0] == seq.axes[1] || seq.axes[1] == seq.axes[2]) return std::nullopt;
  seq.intrinsic = upper == 3;
  return seq;
}

std::string to_string(const EulerSequence& seq) {
  std::string s(3, ' ');
  const char base = seq.intrinsic ? 'X' : 'x';
  for (int n = 0; n < 3; ++n) s[n] = static_cast<char>(base + seq.axes[n]);
  return s;
}

Quat quat_from_euler(const Vec3& angles, const EulerSequence& seq) {
  check(seq);
  const Quat q1 = elementary(seq.axes[0], angles[0]);
  const Quat q2 = elementary(seq.axes[1], angles[1]);
  const Quat q3 = elementary(seq.axes[2], angles[2]);
  // Intrinsic: each rotation about the already rotated axes -> right products.
  return seq.intrinsic ? q1 * q2 * q3 : q3 * q2 * q1;
}

Vec3 euler_from_quat(const Quat& q, const EulerSequence& seq) {
  check(seq);
  // Intrinsic (a, b, c) about (i, j, k) is extrinsic (c, b, a) about (k, j, i):
  // solve the extrinsic problem on the reversed sequence.
  const bool extrinsic = !seq.intrinsic;
  const int i = extrinsic ? seq.axes[0] : seq.axes[2];
  const int j = seq.axes[1];
  const bool proper = seq.axes[0] == seq.axes[2];
  const int k = proper ? 3 - i - j : (extrinsic ? seq.axes[2] : seq.axes[0]);
  const int sign = (i - j) * (j - k) * (k - i) / 2;  // parity of (i, j, k)

  const Vec3 v = q.vec();
  double a, b, c, d;
  if (proper) {
    a = q.w();
    b = v[i];
    c = v[j];
    d = v[k] * sign;
  } else {  // rotate the problem into a proper-Euler one
    a = q.w() - v[j];
    b = v[i] + v[k] * sign;
    c = v[j] + q.w();
    d = v[k] * sign - v[i];
  }
  // Scale-free: no normalisation needed, and a zero quaternion gives zeros.
  double t2 = 2.0 * std::atan2(std::hypot(c, d), std::hypot(a, b));
  const double half_sum = std::atan2(b, a);
  const double half_diff = std::atan2(d, c);
  double t1, t3;
  const bool near_zero = std::abs(t2) <= kGimbalEps;
  const bool near_pi = std::abs(t2 - kPi) <= kGimbalEps;
  if (near_zero || near_pi) {
    // Only t1 + t3 (near 0) or t3 - t1 (near pi) is determined. SciPy puts the
    // whole rotation in the first output angle and sets the third to 0; for
    // intrinsic sequences the outputs are reversed, so zero t1 there instead.
    if (extrinsic) {
      t3 = 0.0;
      t1 = near_zero ? 2.0 * half_sum : -2.0 * half_diff;
    } else {
      t1 = 0.0;
      t3 = near_zero ? 2.0 * half_sum : 2.0 * half_diff;
    }
  } else {
    t1 = half_sum - half_diff;
    t3 = half_sum + half_diff;
  }
  if (!proper) {
    t3 *= sign;
    t2 -= 0.5 * kPi;
  }
  t1 = wrap_pi(t1);
  t3 = wrap_pi(t3);
  return extrinsic ? Vec3(t1, t2, t3) : Vec3(t3, t2, t1);
}

}  // namespace rotavg
