// The options that choose the samples to average (issue 12), shared by
// `average`, `render` and `plot`: --rows A:B, --time T0:T1,
// --angle-about X,Y,Z|METHOD with --positive or --negative, --invert-selection,
// and the exclusions: --exclude-outliers [--outlier-level A], --exclude-rows LIST.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "rotavg/core/rotation_set.hpp"
#include "rotavg/core/selection.hpp"

namespace rotavg::cli {

struct SelectionOptions {
  std::string rows;         // "A:B" as given
  std::string time;         // "T0:T1" as given
  std::string angle_about;  // "X,Y,Z" or a method id
  bool positive = false;
  bool negative = false;
  bool invert = false;
  bool exclude_outliers = false;  // the samples the outlier flags mark, left out
  double outlier_level = 0.01;    // --outlier-level: of the flags
  std::string exclude_rows;       // "3,17,20:25" as given
  // Set by add_selection_options: whether each value option was given (an
  // empty value given is refused, not ignored).
  const CLI::Option* rows_given = nullptr;
  const CLI::Option* time_given = nullptr;
  const CLI::Option* angle_given = nullptr;
  const CLI::Option* outlier_level_given = nullptr;
  const CLI::Option* exclude_rows_given = nullptr;
};

void add_selection_options(CLI::App& cmd, SelectionOptions& options);

// --outlier-level outside (0, 1): UsageError.
void check_outlier_level(const SelectionOptions& options);

// The options as given, e.g. "--rows 0:100 --angle-about ri-rv --positive";
// "all" when there are none.
std::string selection_text(const SelectionOptions& options);

// The samples of `set` the options keep. Throws UsageError (exit code 2) for
// bad usage (a malformed range, --positive without --angle-about, ...) and
// for a selection that does not fit the set or keeps nothing. The outlier
// flags of --exclude-outliers are those of the whole set (about its ri-trim
// mean, as `--samples` and the GUI's outlier column flag them).
SelectionResult apply_selection(const SelectionOptions& options, const RotationSet& set);

}  // namespace rotavg::cli
