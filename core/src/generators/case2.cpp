// Test case 2 (Section 4.3): rotations clustered around a mean, R_i = Rbar exp(phi_i x).
#include <cmath>

#include "parameter_checks.hpp"
#include "rotavg/core/angles.hpp"
#include "rotavg/core/generators.hpp"

namespace rotavg {

Vec3 case2_default_mean() { return Vec3::Constant(kPi / 5.0 / std::sqrt(3.0)); }

void validate(const Case2Options& o) {
  const detail::ParameterChecks check("case2");
  check.count("count", o.count);
  check.within("sigma", o.sigma, 0.0, kMaxGeneratorAngle, "rad");
  check.vec("mean", o.mean_rotvec, kMaxGeneratorAngle, 0.0, "rad");
}

RotationSet generate_case2(const Case2Options& o) {
  return generate_case2(o.count, o.sigma, o.mean_rotvec, o.seed);
}

RotationSet generate_case2(int n, double sigma, const Vec3& mean_rotvec, std::uint64_t seed) {
  validate(Case2Options{n, sigma, mean_rotvec, seed});
  const Quat mean = quat_from_rotvec(mean_rotvec);
  NormalSampler normal(seed);
  RotationSet set;
  set.rotations.reserve(n);
  for (int i = 0; i < n; ++i) {
    const Vec3 phi = normal.vec3(sigma);
    set.rotations.push_back((mean * quat_from_rotvec(phi)).normalized());
  }
  check_generated(set, "case2");
  return set;
}

}  // namespace rotavg
