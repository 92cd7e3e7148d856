// The options that choose the samples to average (issue 12), shared by
// `average`, `render` and `plot`: --rows A:B, --time T0:T1,
// --angle-about X,Y,Z|METHOD with --positive or --negative, --invert-selection,
// and the exclusions: --exclude-outliers [--outlier-level A], --exclude-rows LIST.
// They are core's selection table (request::selection_option_table()).
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "rotavg/core/request/analysis_request.hpp"
#include "rotavg/core/rotation_set.hpp"
#include "rotavg/core/selection.hpp"

namespace rotavg::cli {

using SelectionOptions = request::SelectionRequest;

void add_selection_options(CLI::App& cmd, SelectionOptions& options);

using request::selection_text;  // "--rows 0:100 --angle-about ri-rv --positive", or "all"

// The samples of `set` the options keep (request::select); its refusals are
// UsageErrors (exit code 2).
SelectionResult apply_selection(const SelectionOptions& options, const RotationSet& set);

}  // namespace rotavg::cli
