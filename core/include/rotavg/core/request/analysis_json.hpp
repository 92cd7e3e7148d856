// The JSON document of an analysis, as `rotavg average --json` prints it and
// the Python module's Results.to_dict() returns it: results_to_json (input,
// methods, dispersion) of the samples averaged, and "outliers".
#pragma once

#include <nlohmann/json.hpp>

#include "rotavg/core/request/analyse.hpp"

namespace rotavg::request {

nlohmann::json analysis_to_json(const AnalysisRequest& request, const Analysis& analysis);

}  // namespace rotavg::request
