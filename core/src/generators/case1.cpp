// Test case 1 (Section 4.2): equal angles about axes on a cone around z.
#include <cmath>

#include "parameter_checks.hpp"
#include "rotavg/core/angles.hpp"
#include "rotavg/core/generators.hpp"

namespace rotavg {

void validate_case1(int n, double theta, double alpha) {
  const detail::ParameterChecks check("case1");
  check.count("count", n);
  check.angle("theta", theta);
  check.angle("alpha", alpha);
}

RotationSet generate_case1(int n, double theta, double alpha) {
  validate_case1(n, theta, alpha);
  RotationSet set;
  set.rotations.reserve(n);
  for (int i = 1; i <= n; ++i) {
    const double beta = 2.0 * (i - 1) * kPi / n;
    const Vec3 axis(std::sin(alpha) * std::cos(beta), std::sin(alpha) * std::sin(beta),
                    std::cos(alpha));
    set.rotations.push_back(quat_from_axis_angle(axis, theta));
  }
  check_generated(set, "case1");
  return set;
}

}  // namespace rotavg
