// Test case 2 (Section 4.3): rotations clustered around a mean, R_i = Rbar exp(phi_i x).
#include <cmath>
#include <stdexcept>

#include "rotavg/core/angles.hpp"
#include "rotavg/core/generators.hpp"

namespace rotavg {

Vec3 case2_default_mean() { return Vec3::Constant(kPi / 5.0 / std::sqrt(3.0)); }

RotationSet generate_case2(const Case2Options& o) {
  return generate_case2(o.count, o.sigma, o.mean_rotvec, o.seed);
}

RotationSet generate_case2(int n, double sigma, const Vec3& mean_rotvec, std::uint64_t seed) {
  if (n < 1) throw std::invalid_argument("case2: N must be at least 1");
  if (!std::isfinite(sigma) || sigma < 0.0)
    throw std::invalid_argument("case2: sigma must be finite and non-negative");
  if (!mean_rotvec.allFinite()) throw std::invalid_argument("case2: mean must be finite");
  const Quat mean = quat_from_rotvec(mean_rotvec);
  NormalSampler normal(seed);
  RotationSet set;
  set.rotations.reserve(n);
  for (int i = 0; i < n; ++i) {
    const Vec3 phi = normal.vec3(sigma);
    set.rotations.push_back((mean * quat_from_rotvec(phi)).normalized());
  }
  return set;
}

}  // namespace rotavg
