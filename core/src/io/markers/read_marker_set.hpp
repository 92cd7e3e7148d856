// Marker files inside read_rotations: told by io::sniff, parsed whole, and fitted into one rotation
// per frame.
#pragma once

#include <string>

#include "io/read_input.hpp"
#include "rotavg/core/io/read_rotations.hpp"
#include "rotavg/core/io/sniff.hpp"

namespace rotavg::io::detail {

// The rotations of `input`, a marker file of `kind` (io::sniff: c3d, trc or
// marker_csv). Throws InputError (also for the fit's problems), ReadCancelled.
ReadResult read_marker_set(const Input& input, FileKind kind, const std::string& name,
                           const ReadOptions& options, const Monitor* monitor);

}  // namespace rotavg::io::detail
