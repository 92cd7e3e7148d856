// `rotavg average --samples OUT.csv` and the outlier flags of its table and JSON:
// per sample its residual to each method and its outlier score and flag.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "rotavg/core/outliers.hpp"

namespace rotavg::cli {

// CSV: sample (1-based), label or time, residual_deg_<id> per method (empty when the
// method failed), outlier_score, outlier (0 or 1; both empty without flags).
std::string samples_csv(const RotationSet& set, const std::vector<MethodResult>& results,
                        const std::optional<OutlierFlags>& flags);

// "N samples flagged as outliers (level A, ...)", or why there are no flags.
void print_outliers(const std::optional<OutlierFlags>& flags, const std::string& why);

}  // namespace rotavg::cli
