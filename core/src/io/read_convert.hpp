// One row's components to a unit quaternion, with the checks the file format
// promises: unit quaternions, orthonormal proper matrices, usable axes.
#pragma once

#include <string>

#include "read_layout.hpp"
#include "rotavg/core/rotation.hpp"

namespace rotavg::io::detail {

// A quaternion within this of unit length is normalised; beyond it, an error.
constexpr double kUnitTolerance = 1e-6;
// Deviations below this are rounding of printed digits: fixed without a warning.
constexpr double kRoundingTolerance = 1e-12;

enum class Verdict { ok, warning, error };

// `c` holds the components in the canonical order of the layout's format
// (read_format.hpp). On Verdict::error `message` says why; on
// Verdict::warning it is filled only when `want_warning_text`.
Verdict convert_row(const Layout& layout, const double* c, Quat& out, std::string& message,
                    bool want_warning_text);

}  // namespace rotavg::io::detail
