// Choosing the samples an average uses (issue 12): a range of rows, a time
// range, the samples with a positive (or negative) angle about an axis (the
// paper's step in test case 4: "using the complete data set leaves primarily
// numerical noise"), the inverse, and an external exclusion mask (outlier
// flags, samples picked in the GUI). The command line's --rows, --time,
// --angle-about, --positive/--negative and --invert-selection parse into it.
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rotavg/core/rotation_set.hpp"

namespace rotavg {

// Rows [begin, end), 0-based; `end` empty: to the last row.
struct RowRange {
  std::size_t begin = 0;
  std::optional<std::size_t> end;
};

// Times [from, to], inclusive, in seconds (RotationSet::time: the index when
// the set has no times).
struct TimeRange {
  double from = -std::numeric_limits<double>::infinity();
  double to = std::numeric_limits<double>::infinity();
};

enum class AngleSign { positive, negative };

// The samples whose twist angle about an axis (twist_angle) has a sign; an
// angle of exactly 0 has neither. The axis is a direction, or the axis of a
// method's average over the samples the rows and time range keep (the whole
// set without them; excluded samples left out).
struct AngleAbout {
  std::optional<Vec3> axis;  // unit
  std::string method;        // a method id, when `axis` is empty
  AngleSign sign = AngleSign::positive;
};

struct SampleSelection {
  std::optional<RowRange> rows;
  std::optional<TimeRange> time;
  std::optional<AngleAbout> angle;
  // Keeps the samples the rows, time and angle leave out (and drops the others).
  bool invert = false;
  // Empty, or one flag per sample: true leaves the sample out whatever the
  // rest chooses, `invert` included (outliers, samples picked in the GUI).
  std::vector<bool> excluded;

  bool active() const { return rows || time || angle || invert || !excluded.empty(); }
};

// The command-line forms. Each throws std::invalid_argument with a message
// that quotes the option and the value, e.g. "--rows 5:2: the end is before
// the start".
RowRange parse_row_range(std::string_view text);    // "A:B", "A:" or ":B"
TimeRange parse_time_range(std::string_view text);  // "T0:T1", "T0:" or ":T1"
// "X,Y,Z" (any non-zero length, normalised) or a method id ("ri-rv").
AngleAbout parse_angle_about(std::string_view text, AngleSign sign);
// "3,17,20:25": rows and ranges A:B (0-based, end excluded; A: runs to the
// last row), the form of --exclude-rows, for a set hand-picked in the GUI.
std::vector<RowRange> parse_row_list(std::string_view text);
// One flag per sample of a set of `n`: true on the rows of `list`. Throws
// std::invalid_argument naming the first row past the end.
std::vector<bool> row_mask(const std::vector<RowRange>& list, std::size_t n);
// The rows flagged in `mask` in the form parse_row_list reads, runs of three
// or more as ranges ("3,17,20:25"); "" when none is.
std::string row_list_text(const std::vector<bool>& mask);

struct SelectionResult {
  std::vector<std::size_t> index;  // the kept samples' rows, in order
  RotationSet subset;              // their rotations, weights, labels and times
  std::string description;         // e.g. "rows 0:100, positive angle about [0, 1, 0]"
  std::optional<Vec3> axis;        // the axis of the angle test, when there is one
};

// Throws std::invalid_argument when the selection does not fit the set
// (rows past its end, a mask of another size, a method whose average failed)
// or keeps no sample: an empty selection is never averaged.
SelectionResult select_samples(const RotationSet& set, const SampleSelection& selection);

// What the selection keeps, in words ("all samples" when it is not active);
// `axis` is the resolved axis of a method form, when known.
std::string describe_selection(const SampleSelection& selection, const RotationSet& set,
                               const std::optional<Vec3>& axis = std::nullopt);

}  // namespace rotavg
