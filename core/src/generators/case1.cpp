// Test case 1 (Section 4.2): equal angles about axes on a cone around z.
#include <cmath>
#include <stdexcept>

#include "rotavg/core/angles.hpp"
#include "rotavg/core/generators.hpp"

namespace rotavg {

RotationSet generate_case1(int n, double theta, double alpha) {
  if (n < 1) throw std::invalid_argument("case1: N must be at least 1");
  if (!std::isfinite(theta) || !std::isfinite(alpha))
    throw std::invalid_argument("case1: theta and alpha must be finite");
  RotationSet set;
  set.rotations.reserve(n);
  for (int i = 1; i <= n; ++i) {
    const double beta = 2.0 * (i - 1) * kPi / n;
    const Vec3 axis(std::sin(alpha) * std::cos(beta), std::sin(alpha) * std::sin(beta),
                    std::cos(alpha));
    set.rotations.push_back(quat_from_axis_angle(axis, theta));
  }
  return set;
}

}  // namespace rotavg
