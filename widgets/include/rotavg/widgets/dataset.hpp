// What the window shows: a data set as read, and the results of every method.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rotavg/core/io/read_rotations.hpp"
#include "rotavg/core/methods.hpp"
#include "rotavg/core/outliers.hpp"

namespace rotavg::widgets {

struct Dataset {
  io::ReadResult input;
  io::ReadOptions options;  // as used to read it (format resolved in input.format)
  std::vector<MethodResult> results;
  // The outlier flags about ri-trim's mean at level 0.01 (LoadJob, request::analyse_set,
  // off the GUI thread); `flagged` false: not computed yet.
  std::optional<OutlierFlags> outliers;
  std::string outliers_note;  // why there are none
  bool flagged = false;

  const MethodResult* result(const std::string& id) const { return find_result(results, id); }
};

// The flags of `set` about the ri-trim result in `results` (one pass over the
// set; ri-trim is computed when not there), or nullopt and why in `note`.
std::optional<OutlierFlags> outlier_flags_of(const RotationSet& set,
                                             const std::vector<MethodResult>& results, double level,
                                             std::string& note);

// The sample in the representation of `format` (e.g. "w, x, y, z" for
// quat-wxyz), 6 significant digits; angles in degrees when `degrees`.
std::string format_input(const Quat& q, const std::string& format, bool degrees);

}  // namespace rotavg::widgets
