// What the window shows: a data set as read, and the results of every method.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "rotavg/core/io/read_rotations.hpp"
#include "rotavg/core/methods.hpp"

namespace rotavg::widgets {

struct Dataset {
  io::ReadResult input;
  io::ReadOptions options;  // as used to read it (format resolved in input.format)
  std::vector<MethodResult> results;

  const MethodResult* result(const std::string& id) const { return find_result(results, id); }
};

// The sample in the representation of `format` (e.g. "w, x, y, z" for
// quat-wxyz), 6 significant digits; angles in degrees when `degrees`.
std::string format_input(const Quat& q, const std::string& format, bool degrees);

}  // namespace rotavg::widgets
