// The table of `rotavg average --samples OUT.csv` and of the window's Export
// Samples: per sample its residual to each method and its outlier score and flag.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "rotavg/core/outliers.hpp"

namespace rotavg {

// CSV: sample (1-based), label or time, residual_deg_<id> per method (empty when the
// method failed), outlier_score, outlier (0 or 1; both empty without flags); numbers
// in %.17g. `flags` are by the rows of `set`.
std::string samples_csv(const RotationSet& set, const std::vector<MethodResult>& results,
                        const std::optional<OutlierFlags>& flags);

}  // namespace rotavg
