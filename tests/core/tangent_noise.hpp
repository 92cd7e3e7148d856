// Seeded tangent-space noise about a known rotation, the same numbers on every
// standard library (own uniform and Box-Muller normal, not std:: distributions):
// q_i = truth * exp(e_i) with e_i = A z_i, z_i standard normal or Student t.
#pragma once

#include <cmath>
#include <cstdint>
#include <random>

#include "rotavg/core/angles.hpp"
#include "rotavg/core/rotation_set.hpp"

namespace rotavg::test {

class NoiseSource {
 public:
  explicit NoiseSource(std::uint64_t seed) : gen_(seed) {}
  double uniform() { return (static_cast<double>(gen_() >> 11) + 0.5) * 0x1.0p-53; }  // (0, 1)
  double normal() {  // Box & Muller 1958
    return std::sqrt(-2 * std::log(uniform())) * std::cos(2 * kPi * uniform());
  }
  // Student t with `dof` degrees of freedom: normal / sqrt(chi2_dof / dof), scaled to unit
  // variance (dof > 2).
  double student(int dof) {
    double chi2 = 0;
    for (int k = 0; k < dof; ++k) {
      const double z = normal();
      chi2 += z * z;
    }
    return normal() / std::sqrt(chi2 / dof) * std::sqrt((dof - 2.0) / dof);
  }
  Vec3 normal3() { return Vec3(normal(), normal(), normal()); }
  Quat rotation() {  // uniform on SO(3)
    return Quat(normal(), normal(), normal(), normal()).normalized();
  }

 private:
  std::mt19937_64 gen_;
};

// n samples truth * exp(shape * z), z standard normal (dof 0) or unit-variance t.
inline RotationSet tangent_noise(NoiseSource& src, const Quat& truth, int n, const Mat3& shape,
                                 int dof = 0) {
  RotationSet s;
  for (int i = 0; i < n; ++i) {
    const Vec3 z =
        dof > 0 ? Vec3(src.student(dof), src.student(dof), src.student(dof)) : src.normal3();
    s.rotations.push_back(truth * quat_from_rotvec(shape * z));
  }
  return s;
}

}  // namespace rotavg::test
