#include "cli/selection_options.hpp"

#include <cstdio>
#include <stdexcept>

#include "cli/commands.hpp"
#include "rotavg/core/outliers.hpp"

namespace rotavg::cli {
namespace {

bool given(const CLI::Option* option, const std::string& value) {
  return option != nullptr ? option->count() > 0 : !value.empty();
}

SampleSelection parse(const SelectionOptions& o) {
  SampleSelection s;
  const bool angle = given(o.angle_given, o.angle_about);
  if (o.positive && o.negative) throw UsageError("--positive and --negative: give one of them");
  if (angle && !o.positive && !o.negative)
    throw UsageError("--angle-about " + o.angle_about +
                     ": give --positive or --negative (which sign of the angle to keep)");
  if (!angle && (o.positive || o.negative))
    throw UsageError(std::string(o.positive ? "--positive" : "--negative") +
                     ": needs --angle-about X,Y,Z|METHOD (the angle about which axis)");
  try {
    if (given(o.rows_given, o.rows)) s.rows = parse_row_range(o.rows);
    if (given(o.time_given, o.time)) s.time = parse_time_range(o.time);
    if (angle)
      s.angle =
          parse_angle_about(o.angle_about, o.positive ? AngleSign::positive : AngleSign::negative);
    if (given(o.exclude_rows_given, o.exclude_rows)) parse_row_list(o.exclude_rows);  // checked
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  s.invert = o.invert;
  return s;
}

// The exclusion mask of --exclude-rows and --exclude-outliers over `set` (empty: none).
std::vector<bool> excluded(const SelectionOptions& o, const RotationSet& set) {
  std::vector<bool> mask;
  try {
    if (given(o.exclude_rows_given, o.exclude_rows))
      mask = row_mask(parse_row_list(o.exclude_rows), set.size());
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  if (!o.exclude_outliers) return mask;
  OutlierFlags flags;
  try {
    flags = flag_outliers(set, o.outlier_level);
  } catch (const std::exception& e) {
    throw UsageError(std::string("--exclude-outliers: no outlier flags: ") + e.what());
  }
  mask.resize(set.size(), false);
  for (std::size_t i = 0; i < set.size(); ++i)
    if (flags.flagged[i]) mask[i] = true;
  return mask;
}

}  // namespace

void add_selection_options(CLI::App& cmd, SelectionOptions& o) {
  o.rows_given =
      cmd.add_option("--rows", o.rows,
                     "Use (average, draw) only rows A to B-1 (0-based, the end excluded, as in "
                     "Python); A: runs to the last row, :B starts at the first")
          ->type_name("A:B");
  o.time_given = cmd.add_option("--time", o.time,
                                "Use only the samples with time T0 <= t <= T1 seconds (a "
                                "time, t or frame column, a marker file's frame times; the row "
                                "index without times); T0: or :T1 leave an end open")
                     ->type_name("T0:T1");
  o.angle_given =
      cmd.add_option("--angle-about", o.angle_about,
                     "With --positive or --negative: keep the samples whose angle about an "
                     "axis (the twist of a swing-twist decomposition: the pendulum angle) has "
                     "that sign; the axis is a direction X,Y,Z or a method id, whose average "
                     "of the samples --rows and --time keep gives the axis")
          ->type_name("X,Y,Z|METHOD");
  cmd.add_flag("--positive", o.positive,
               "With --angle-about: keep the samples with a positive angle (0 is neither)");
  cmd.add_flag("--negative", o.negative,
               "With --angle-about: keep the samples with a negative angle");
  cmd.add_flag("--invert-selection", o.invert,
               "Keep the samples --rows, --time and --angle-about leave out, and only those");
  cmd.add_flag("--exclude-outliers", o.exclude_outliers,
               "Leave out the samples flagged as outliers (of the whole set, at --outlier-level), "
               "whatever the other options keep");
  o.outlier_level_given =
      cmd.add_option("--outlier-level", o.outlier_level,
                     "The level of the outlier flags, in (0, 1): a sample whose residual to "
                     "ri-trim exceeds sqrt(chi2_3 quantile(1 - A)) robust sigmas is flagged")
          ->capture_default_str()
          ->type_name("A");
  o.exclude_rows_given =
      cmd.add_option("--exclude-rows", o.exclude_rows,
                     "Leave out these rows (0-based), whatever the other options keep: rows and "
                     "ranges A:B (end excluded) or A: separated by commas, e.g. 3,17,20:25")
          ->type_name("LIST");
}

void check_outlier_level(const SelectionOptions& o) {
  if (!(o.outlier_level > 0 && o.outlier_level < 1))
    throw UsageError("--outlier-level: must be between 0 and 1 (exclusive), e.g. 0.01");
}

std::string selection_text(const SelectionOptions& o) {
  std::string s;
  const auto add = [&s](const std::string& part) { s += (s.empty() ? "" : " ") + part; };
  if (given(o.rows_given, o.rows)) add("--rows " + o.rows);
  if (given(o.time_given, o.time)) add("--time " + o.time);
  if (given(o.angle_given, o.angle_about)) add("--angle-about " + o.angle_about);
  if (o.positive) add("--positive");
  if (o.negative) add("--negative");
  if (o.invert) add("--invert-selection");
  if (given(o.exclude_rows_given, o.exclude_rows)) add("--exclude-rows " + o.exclude_rows);
  if (o.exclude_outliers) {
    add("--exclude-outliers");
    if (o.outlier_level_given != nullptr && o.outlier_level_given->count() > 0) {
      char level[32];
      std::snprintf(level, sizeof level, "%g", o.outlier_level);
      add(std::string("--outlier-level ") + level);
    }
  }
  return s.empty() ? "all" : s;
}

SelectionResult apply_selection(const SelectionOptions& options, const RotationSet& set) {
  check_outlier_level(options);
  SampleSelection selection = parse(options);
  selection.excluded = excluded(options, set);
  try {
    return select_samples(set, selection);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
}

}  // namespace rotavg::cli
