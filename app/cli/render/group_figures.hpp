// `rotavg render` and `plot` with --group-by: one figure per group of a
// table, to -o 'out-{key}.png'. {key} is the group's cells joined by `_`,
// every character but letters, digits, `.` and `-` replaced by `-`.
// (--group COL=VALUE,... draws one group: the reader keeps only its rows.)
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "cli/input_options.hpp"

namespace rotavg::cli {

// When opt.read.group_by is set: reads the table once for its groups, then
// calls draw(input, output) per group in order of first appearance, with
// --group set to that group (--group-by cleared) and {key} replaced in
// `output`; returns true. False (nothing done) without --group-by. Throws
// UsageError for an -o without {key}, standard input, two groups with the
// same {key}, or a key cell holding ',' or '='.
bool for_each_group_figure(
    const InputOptions& input, const std::string& output,
    const std::function<void(const InputOptions&, const std::string&)>& draw);

// run(options) once per group figure, on a copy of `opt` (an Options with
// `input` and `output`) whose input and output are the group's; once on `opt`
// without --group-by. `table` is the input the groups are read with.
template <typename Options, typename Run>
void run_per_group_figure(const Options& opt, const InputOptions& table, Run run) {
  const auto draw = [&](const InputOptions& input, const std::string& output) {
    Options one = opt;
    one.input = input;
    one.output = output;
    run(one);
  };
  if (!for_each_group_figure(table, opt.output, draw)) draw(opt.input, opt.output);
}

}  // namespace rotavg::cli
