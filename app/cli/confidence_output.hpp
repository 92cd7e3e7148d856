// The text of `rotavg average`'s confidence regions and of the data set's
// dispersion, printed below the results table.
#pragma once

#include <vector>

#include "rotavg/core/confidence.hpp"

namespace rotavg::cli {

// One row per method: semi-axes, axis cone and angle interval, in degrees.
void print_confidence(const std::vector<MethodResult>& results, const ConfidenceOptions& options);
// Standard deviations and principal axes of the samples about one average.
void print_dispersion(const SetDispersion& dispersion);

}  // namespace rotavg::cli
