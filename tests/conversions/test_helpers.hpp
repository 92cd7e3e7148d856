// Independent reference formulas and sample angles shared by the conversion tests.
#pragma once

#include <cmath>
#include <random>
#include <vector>

#include "rotavg/core/angles.hpp"
#include "rotavg/core/rotation.hpp"

namespace rotavg::test {

// Rodrigues' formula, written out without quaternions (independent of the code under test).
inline Mat3 rodrigues(const Vec3& unit_axis, double angle) {
  Mat3 k;
  k << 0, -unit_axis.z(), unit_axis.y(), unit_axis.z(), 0, -unit_axis.x(), -unit_axis.y(),
      unit_axis.x(), 0;
  return Mat3::Identity() + std::sin(angle) * k + (1.0 - std::cos(angle)) * k * k;
}

// Elementary rotation about lab axis 0, 1 or 2.
inline Mat3 elementary_matrix(int axis, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  Mat3 m = Mat3::Identity();
  const int a = (axis + 1) % 3, b = (axis + 2) % 3;
  m(a, a) = c;
  m(a, b) = -s;
  m(b, a) = s;
  m(b, b) = c;
  return m;
}

inline Vec3 random_unit(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (;;) {
    const Vec3 v(u(rng), u(rng), u(rng));
    const double n = v.norm();
    if (n > 1e-3 && n <= 1.0) return v / n;
  }
}

// Angles in [0, pi] with the hard cases: exactly 0, 1e-9, near and exactly pi.
inline std::vector<double> test_angles() {
  std::vector<double> a = {0.0,        1e-300,     1e-15,      1e-12,       1e-9, 1e-6,
                           1e-3,       0.5,        1.0,        kPi / 2.0,   2.0,  3.0,
                           kPi - 1e-3, kPi - 1e-6, kPi - 1e-9, kPi - 1e-12, kPi};
  for (int i = 1; i < 20; ++i) a.push_back(kPi * i / 20.0);
  return a;
}

inline bool all_finite(const Quat& q) { return q.coeffs().allFinite(); }

// Distance between rotations that ignores the quaternion sign.
inline double quat_distance(const Quat& a, const Quat& b) {
  return std::min((a.coeffs() - b.coeffs()).norm(), (a.coeffs() + b.coeffs()).norm());
}

}  // namespace rotavg::test
