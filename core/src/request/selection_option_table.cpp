// The selection options (SelectionRequest), one entry each, and what they
// select: the one place the command line's --rows ... --exclude-rows are read.
#include <cstdio>
#include <cstdlib>

#include "rotavg/core/outliers.hpp"
#include "rotavg/core/request/analysis_request.hpp"
#include "rotavg/core/request/select.hpp"
#include "rotavg/core/selection.hpp"
#include "rotavg/core/text.hpp"

namespace rotavg::request {
namespace {

using Entry = Option<SelectionRequest>;

Entry text(std::string key, std::string flag, std::string type_name, std::string help,
           std::string SelectionRequest::*field, void (*check)(const std::string&)) {
  return text_option<SelectionRequest>(std::move(key), std::move(flag), std::move(type_name),
                                       std::move(help), field, check);
}

Entry flag(std::string key, std::string flag_name, std::string help,
           bool SelectionRequest::*field) {
  return flag_option<SelectionRequest>(std::move(key), std::move(flag_name), std::move(help),
                                       field);
}

Entry outlier_level_entry() {
  return value_option<SelectionRequest>(
      "outlier_level", "--outlier-level", "A",
      "The level of the outlier flags, in (0, 1): the chance that a clean set, of any size, "
      "has any flag at all (each sample's residual at ri-trim's mean, its Mahalanobis "
      "distance against the inliers' robust covariance, at the Sidak level 1 - (1 - A)^(1/n))",
      [](const SelectionRequest& s) {
        return s.outlier_level ? exact_number(*s.outlier_level) : std::string();
      },
      [](SelectionRequest& s, const std::string& v) {
        s.outlier_level =
            fraction_from(v, "--outlier-level: must be between 0 and 1 (exclusive), e.g. 0.01");
      });
}

OptionTable<SelectionRequest> make_table() {
  return {
      text("rows", "--rows", "A:B",
           "Use (average, draw) only rows A to B-1 (0-based, the end excluded, as in Python); A: "
           "runs to the last row, :B starts at the first",
           &SelectionRequest::rows, [](const std::string& v) { parse_row_range(v); }),
      text("time", "--time", "T0:T1",
           "Use only the samples with time T0 <= t <= T1 seconds (a time, t or frame column, a "
           "marker file's frame times; the row index without times); T0: or :T1 leave an end "
           "open",
           &SelectionRequest::time, [](const std::string& v) { parse_time_range(v); }),
      text("angle_about", "--angle-about", "X,Y,Z|METHOD",
           "With --positive or --negative: keep the samples whose angle about an axis (the "
           "twist of a swing-twist decomposition: the pendulum angle) has that sign; the axis "
           "is a direction X,Y,Z or a method id, whose average of the samples --rows and --time "
           "keep gives the axis",
           &SelectionRequest::angle_about,
           [](const std::string& v) { parse_angle_about(v, AngleSign::positive); }),
      flag("positive", "--positive",
           "With --angle-about: keep the samples with a positive angle (0 is neither)",
           &SelectionRequest::positive),
      flag("negative", "--negative", "With --angle-about: keep the samples with a negative angle",
           &SelectionRequest::negative),
      flag("invert_selection", "--invert-selection",
           "Keep the samples --rows, --time and --angle-about leave out, and only those",
           &SelectionRequest::invert),
      flag("exclude_outliers", "--exclude-outliers",
           "Leave out the samples flagged as outliers among those the other options keep (at "
           "--outlier-level): the flags `average` prints for that selection",
           &SelectionRequest::exclude_outliers),
      outlier_level_entry(),
      text("exclude_rows", "--exclude-rows", "LIST",
           "Leave out these rows (0-based), whatever the other options keep: rows and ranges A:B "
           "(end excluded) or A: separated by commas, e.g. 3,17,20:25",
           &SelectionRequest::exclude_rows, [](const std::string& v) { parse_row_list(v); }),
  };
}

// The selection of the request; std::invalid_argument for usage the table's
// checks cannot see alone (a sign without an axis, both signs).
SampleSelection parse(const SelectionRequest& o) {
  SampleSelection s;
  const bool angle = !o.angle_about.empty();
  if (o.positive && o.negative)
    throw std::invalid_argument("--positive and --negative: give one of them");
  if (angle && !o.positive && !o.negative)
    throw std::invalid_argument("--angle-about " + o.angle_about +
                                ": give --positive or --negative (which sign of the angle to "
                                "keep)");
  if (!angle && (o.positive || o.negative))
    throw std::invalid_argument(std::string(o.positive ? "--positive" : "--negative") +
                                ": needs --angle-about X,Y,Z|METHOD (the angle about which axis)");
  if (!o.rows.empty()) s.rows = parse_row_range(o.rows);
  if (!o.time.empty()) s.time = parse_time_range(o.time);
  if (angle)
    s.angle =
        parse_angle_about(o.angle_about, o.positive ? AngleSign::positive : AngleSign::negative);
  s.invert = o.invert;
  return s;
}

}  // namespace

const OptionTable<SelectionRequest>& selection_option_table() {
  static const OptionTable<SelectionRequest> table = make_table();
  return table;
}

std::string selection_text(const SelectionRequest& o) {
  std::string s;
  const auto add = [&s](const std::string& part) { s += (s.empty() ? "" : " ") + part; };
  if (!o.rows.empty()) add("--rows " + o.rows);
  if (!o.time.empty()) add("--time " + o.time);
  if (!o.angle_about.empty()) add("--angle-about " + o.angle_about);
  if (o.positive) add("--positive");
  if (o.negative) add("--negative");
  if (o.invert) add("--invert-selection");
  if (!o.exclude_rows.empty()) add("--exclude-rows " + o.exclude_rows);
  if (o.exclude_outliers) {
    add("--exclude-outliers");
    if (o.outlier_level) {  // the flags' level belongs to the selection only beside it
      char level[32];
      std::snprintf(level, sizeof level, "%g", *o.outlier_level);
      add(std::string("--outlier-level ") + level);
    }
  }
  return s.empty() ? "all" : s;
}

SelectionRequest selection_keeping(const std::vector<bool>& kept) {
  SelectionRequest s;
  std::vector<bool> out = kept;
  out.flip();
  s.exclude_rows = row_list_text(out);
  return s;
}

SelectionResult select(const SelectionRequest& request, const RotationSet& set) {
  SampleSelection selection = parse(request);
  if (!request.exclude_rows.empty())
    selection.excluded = row_mask(parse_row_list(request.exclude_rows), set.size());
  if (request.exclude_outliers) {
    // The flags of the samples the rest of the selection keeps: those `average` prints
    // for that selection (issue 29), not those of the whole set.
    const SelectionResult kept = select_samples(set, selection);
    OutlierFlags flags;
    try {
      flags = flag_outliers(kept.subset, request.level());
    } catch (const std::exception& e) {
      throw std::invalid_argument(std::string("--exclude-outliers: no outlier flags: ") + e.what());
    }
    selection.excluded.resize(set.size(), false);
    for (std::size_t k = 0; k < kept.index.size(); ++k)
      if (flags.flagged[k]) selection.excluded[kept.index[k]] = true;
  }
  return select_samples(set, selection);
}

}  // namespace rotavg::request
