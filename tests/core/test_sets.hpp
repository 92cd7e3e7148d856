// Small data sets built directly from their definitions in the paper, so the
// method tests do not depend on the generators they also check.
#pragma once

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "rotavg/core/angles.hpp"
#include "rotavg/core/methods.hpp"
#include "rotavg/core/rotation_set.hpp"

namespace rotavg::test {

// Test case 1 (Section 4.2): N rotations by theta about axes at angle alpha
// from z, evenly spaced in azimuth.
inline RotationSet case1(int n, double theta, double alpha) {
  RotationSet s;
  for (int i = 0; i < n; ++i) {
    const double beta = 2.0 * i * kPi / n;
    const Vec3 axis(std::sin(alpha) * std::cos(beta), std::sin(alpha) * std::sin(beta),
                    std::cos(alpha));
    s.rotations.push_back(quat_from_rotvec(theta * axis));
  }
  return s;
}

// Test case 3 (Section 4.4): pi/3 about x, pi/2 about y, pi about z.
inline RotationSet case3() {
  RotationSet s;
  s.rotations = {quat_from_rotvec(Vec3(kPi / 3, 0, 0)), quat_from_rotvec(Vec3(0, kPi / 2, 0)),
                 quat_from_rotvec(Vec3(0, 0, kPi))};
  return s;
}

inline Quat random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Quat(n(rng), n(rng), n(rng), n(rng)).normalized();
}

// Rotations clustered about `mean`: mean * exp(phi_i), phi_i ~ N(0, sigma^2).
inline RotationSet clustered(std::mt19937_64& rng, const Quat& mean, int n, double sigma) {
  std::normal_distribution<double> d(0.0, sigma);
  RotationSet s;
  for (int i = 0; i < n; ++i) {
    s.rotations.push_back(mean * quat_from_rotvec(Vec3(d(rng), d(rng), d(rng))));
  }
  return s;
}

inline double angle_between(const Quat& a, const Quat& b) { return geodesic_distance(a, b); }

// Every averaging method's id, in the catalog's order.
inline const std::vector<std::string>& all_ids() {
  static const std::vector<std::string> ids = parse_method_list("all");
  return ids;
}

// Whether one of the result's caveats holds `text`.
inline bool mentions(const MethodResult& r, const std::string& text) {
  for (const std::string& w : r.warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

}  // namespace rotavg::test
