// Marker files inside read_rotations: detected by their first bytes (and
// name), parsed whole, and fitted into one rotation per frame.
#pragma once

#include <optional>
#include <string>

#include "io/read_input.hpp"
#include "rotavg/core/io/read_rotations.hpp"

namespace rotavg::io::detail {

// The rotations of `input` when it holds a marker file, else nothing.
// Throws InputError (also for the fit's problems), ReadCancelled.
std::optional<ReadResult> read_marker_set(const Input& input, const std::string& path,
                                          const std::string& name, const ReadOptions& options,
                                          const Monitor* monitor);

}  // namespace rotavg::io::detail
