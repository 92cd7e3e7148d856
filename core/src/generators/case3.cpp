// Test case 3 (Section 4.4): three large rotations about the principal axes.
#include "rotavg/core/angles.hpp"
#include "rotavg/core/generators.hpp"

namespace rotavg {

RotationSet generate_case3() {
  RotationSet set;
  set.rotations = {quat_from_axis_angle(Vec3::UnitX(), kPi / 3.0),
                   quat_from_axis_angle(Vec3::UnitY(), kPi / 2.0),
                   quat_from_axis_angle(Vec3::UnitZ(), kPi)};
  check_generated(set, "case3");
  return set;
}

}  // namespace rotavg
