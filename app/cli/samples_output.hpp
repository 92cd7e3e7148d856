// The outlier flags of `rotavg average` in words (its --samples table: core's
// samples_csv, samples_csv.hpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "rotavg/core/outliers.hpp"
#include "rotavg/core/samples_csv.hpp"

namespace rotavg::cli {

// "N samples flagged as outliers (level A, ...)", or why there are no flags.
void print_outliers(const std::optional<OutlierFlags>& flags, const std::string& why);

}  // namespace rotavg::cli
