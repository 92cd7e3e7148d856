// `rotavg markers FILE --list`: the labels grouped by subject with their
// gaps, the model outputs apart, and the rigid clusters found in the data.
#pragma once

#include <string>

#include "rotavg/core/markers_survey.hpp"

namespace rotavg::cli {

std::string markers_list_text(const std::string& path, const MarkerTrajectories& data,
                              const MarkerSurvey& survey);

}  // namespace rotavg::cli
