// The samples a SelectionRequest keeps: the one reading of the selection
// options, for every front end.
#pragma once

#include "rotavg/core/request/analysis_request.hpp"
#include "rotavg/core/selection.hpp"

namespace rotavg::request {

// Throws std::invalid_argument for usage the options' own checks cannot see
// (a sign without --angle-about, both signs), a selection that does not fit
// the set or keeps nothing. The flags of --exclude-outliers are those of the
// samples the rest of the selection keeps (about their ri-trim mean).
SelectionResult select(const SelectionRequest& request, const RotationSet& set);

}  // namespace rotavg::request
