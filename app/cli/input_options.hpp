// The input options every command that reads a data set shares: FILE|-,
// --format, --degrees, --weights, --label, --time-column, --orthonormalize, --markers,
// --marker-reference.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

#include "rotavg/core/io/read_rotations.hpp"

namespace rotavg::cli {

struct InputOptions {
  std::string path;  // "-" is standard input
  io::ReadOptions read;
};

// Adds the positional FILE|- (required) and the reading options to `cmd`.
void add_input_options(CLI::App& cmd, InputOptions& options);

// Adds --markers and the reference-shape flag (marker files' rigid fit) to
// `cmd`: `rotavg markers` calls it --reference, add_input_options (average,
// render, which has a --reference of its own) --marker-reference.
void add_marker_options(CLI::App& cmd, io::ReadOptions& read, const std::string& reference_flag);

// Reads the data set; prints its warnings to stderr as "rotavg: warning: ...".
// Throws io::InputError.
io::ReadResult load_input(const InputOptions& options);

}  // namespace rotavg::cli
