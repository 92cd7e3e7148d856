// --confidence, --bootstrap and --seed, shared by `rotavg average` and
// `rotavg render` (which draws the regions): core's confidence table.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>

#include "rotavg/core/confidence_region.hpp"
#include "rotavg/core/request/analysis_request.hpp"

namespace rotavg::cli {

using ConfidenceFlags = request::ConfidenceRequest;

void add_confidence_options(CLI::App& cmd, ConfidenceFlags& flags);

// The regions asked for, or none without --confidence (every value was
// checked while parsing).
std::optional<ConfidenceOptions> confidence_options(const ConfidenceFlags& flags);

}  // namespace rotavg::cli
