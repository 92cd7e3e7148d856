// One row's components to a unit quaternion, with the checks the file format
// promises: unit quaternions, orthonormal proper matrices, usable axes.
#pragma once

#include <string>

#include "io/text/read_layout.hpp"
#include "rotavg/core/rotation.hpp"

namespace rotavg::io::detail {

// A quaternion within this of unit length is normalised; beyond it, an error.
constexpr double kUnitTolerance = 1e-6;
// Deviations below this are rounding of printed digits: fixed without a warning.
constexpr double kRoundingTolerance = 1e-12;

enum class Verdict { ok, warning, error };

// Angles beyond this many radians (about 159155 turns) are refused: the
// rotation they stand for is mostly rounding (the spacing of doubles there is
// 1e-10 rad and grows with the value), and no measured angle comes near it.
constexpr double kMaxAngle = 1e6;

// `c` holds the components in the canonical order of the layout's format
// (rotavg/core/io/rotation_format.hpp). On Verdict::error `message` says why and `component` is
// the canonical index of the component at fault (-1: the row as a whole); on
// Verdict::warning `message` is filled only when `want_warning_text`.
Verdict convert_row(const Layout& layout, const double* c, Quat& out, std::string& message,
                    bool want_warning_text, int& component);

}  // namespace rotavg::io::detail
