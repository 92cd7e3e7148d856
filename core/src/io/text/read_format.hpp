// The rotation formats of a data set file and the header names of their
// components (see /work/format-contract.md and the README's "File formats").
#pragma once

#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rotavg/core/euler.hpp"

namespace rotavg::io::detail {

enum class Kind { matrix, quat, rotvec, axis_angle, euler };

struct Format {
  Kind kind = Kind::quat;
  std::string name;  // canonical, e.g. "quat-xyzw", "euler-ZYX"
  // Component index (in the canonical order below) of the k-th rotation
  // column when columns are taken by position, e.g. quat-xyzw: 1, 2, 3, 0.
  std::array<int, 9> positional{0, 1, 2, 3, 4, 5, 6, 7, 8};
  EulerSequence euler;
};

// Canonical component order: matrix r11..r33 row-major; quat w, x, y, z;
// rotvec x, y, z; axis-angle ax, ay, az, angle; euler a1, a2, a3.
int component_count(Kind kind);
// Accepted header names (lower case) of each component, canonical name first.
const std::vector<std::vector<std::string>>& component_names(Kind kind);

// Three header names (lower case) that are Euler angles without a sequence
// (yaw, pitch, roll; heading, attitude, bank; phi, theta, psi; alpha, beta,
// gamma; a unit after the word, as in yaw_deg, is allowed): the refusal that
// asks for --format euler-<seq>; "" for anything else.
std::string euler_header_refusal(const std::vector<std::string>& names);

// A format name other than "auto"; nullopt if unknown.
std::optional<Format> parse_format(std::string_view name);
std::vector<std::string> format_names();  // "auto" first

// Whether angles in this format are affected by --degrees.
bool has_angles(Kind kind);

}  // namespace rotavg::io::detail
