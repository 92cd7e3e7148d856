// The rotation formats of a data set, one table for reading, writing and
// messages: their names ("quat-wxyz", "euler-ZYX"), the header names of their
// components, and a rotation's components in a format. The reader
// (read_rotations), the writer (write_rotations), the window's format dialog
// and input column and the Python module all take the formats from here.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rotavg/core/euler.hpp"
#include "rotavg/core/rotation.hpp"

namespace rotavg::io {

enum class RotationKind { matrix, quat, rotvec, axis_angle, euler };

struct RotationFormat {
  RotationKind kind = RotationKind::quat;
  std::string name;  // canonical, e.g. "quat-xyzw", "euler-ZYX"
  // Component index (in the canonical order below) of the k-th rotation
  // column when columns are taken by position, e.g. quat-xyzw: 1, 2, 3, 0.
  std::array<int, 9> positional{0, 1, 2, 3, 4, 5, 6, 7, 8};
  EulerSequence euler;
};

// Canonical component order: matrix r11..r33 row-major; quat w, x, y, z;
// rotvec x, y, z; axis-angle ax, ay, az, angle; euler a1, a2, a3.
int component_count(RotationKind kind);
// Accepted header names (lower case) of each component, canonical name first.
const std::vector<std::vector<std::string>>& component_names(RotationKind kind);
// Three header names (lower case) that are Euler angles without a sequence
// (yaw, pitch, roll; heading, attitude, bank; phi, theta, psi; alpha, beta,
// gamma; a unit after the word, as in yaw_deg, is allowed): the refusal that
// asks for --format euler-<seq>; "" for anything else.
std::string euler_header_refusal(const std::vector<std::string>& names);
// Whether angles in this kind are affected by --degrees.
bool has_angles(RotationKind kind);

// A format name other than "auto" (case-insensitive, an Euler sequence keeps
// its case: upper intrinsic, lower extrinsic); nullopt if unknown.
std::optional<RotationFormat> parse_rotation_format(std::string_view name);
// The canonical format of a kind: matrix, quat-wxyz, rotvec, axis-angle
// (Euler formats need a sequence: parse_rotation_format("euler-ZYX")).
RotationFormat canonical_format(RotationKind kind);
// "auto", "matrix", "quat-wxyz", "quat-xyzw", "rotvec", "axis-angle", then the
// 24 Euler formats (12 intrinsic "euler-XYZ"..., 12 extrinsic "euler-xyz"...).
std::vector<std::string> rotation_format_names();
// The list for messages: "matrix, quat-wxyz, quat-xyzw, rotvec, axis-angle,
// euler-<seq> (e.g. euler-ZYX intrinsic, euler-zyx extrinsic)".
std::string rotation_format_list();

// The header names a writer gives the columns, in the format's column order
// ("qx", "qy", "qz", "qw" for quat-xyzw).
std::vector<std::string> column_names(const RotationFormat& format);
// `q`'s components in the format's column order (angles in radians): the
// matrix row-major, the quaternion as stored, rotvec and axis-angle with
// angles in [0, pi], Euler angles in SciPy's convention. Returns the count.
int rotation_components(const RotationFormat& format, const Quat& q, double* out);

}  // namespace rotavg::io
