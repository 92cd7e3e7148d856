// Euler angles in SciPy's convention: an upper-case sequence ("ZYX") is
// intrinsic (rotations about the moving body axes), a lower-case one ("zyx")
// extrinsic (about the fixed lab axes). All 12 sequences: 6 Tait-Bryan (xyz,
// ...) and 6 proper Euler (zxz, ...). Angles are radians; callers convert
// degrees. The conversions throw std::invalid_argument for a sequence
// parse_euler_sequence would not return (axis outside 0-2, adjacent repeat).
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "rotavg/core/rotation.hpp"

namespace rotavg {

struct EulerSequence {
  std::array<int, 3> axes{0, 1, 2};  // 0 = x, 1 = y, 2 = z; adjacent axes differ
  bool intrinsic = false;
};

// "XYZ", "zxz", ...: nullopt for mixed case, a length other than 3, letters
// other than x/y/z or repeated adjacent axes.
std::optional<EulerSequence> parse_euler_sequence(std::string_view text);
// Upper case for intrinsic, lower case for extrinsic, e.g. "ZYX" or "zxz".
std::string to_string(const EulerSequence& seq);

// Intrinsic "XYZ" (a, b, c): R = Rx(a) Ry(b) Rz(c); extrinsic "xyz" (a, b, c):
// R = Rz(c) Ry(b) Rx(a).
Quat quat_from_euler(const Vec3& angles_rad, const EulerSequence& seq);

// SciPy's ranges: first and third angle in [-pi, pi], second in [0, pi]
// (proper Euler) or [-pi/2, pi/2] (Tait-Bryan). At gimbal lock the third
// angle is set to 0 and the first carries the whole rotation about the
// repeated direction, as SciPy does. Never NaN.
Vec3 euler_from_quat(const Quat& q, const EulerSequence& seq);

}  // namespace rotavg
