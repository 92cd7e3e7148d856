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
// The positional FILE|- alone (required; read as data: no output may replace it).
void add_input_file(CLI::App& cmd, std::string& path);

// Adds --markers and --marker-reference (marker files' rigid fit) to `cmd`,
// for `rotavg markers`, where --reference is the old name of the latter
// (average and render read every option: render's --reference is its figure).
void add_marker_options(CLI::App& cmd, io::ReadOptions& read);

// Prints the reader's warnings to stderr as "rotavg: warning: ...".
void print_warnings(const io::ReadResult& result);

// Reads the data set; prints its warnings to stderr as "rotavg: warning: ...".
// Throws io::InputError.
io::ReadResult load_input(const InputOptions& options);

}  // namespace rotavg::cli
