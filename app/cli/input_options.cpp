#include "cli/input_options.hpp"

#include <iostream>

#include "cli/commands.hpp"
#include "cli/request_options.hpp"
#include "rotavg/core/request/analysis_request.hpp"

namespace rotavg::cli {

void add_input_file(CLI::App& cmd, std::string& path) {
  read_as_data(cmd.add_option("FILE", path,
                              "Data set: CSV, TSV or whitespace-separated text, `#` comments, "
                              "optional header; `-` reads standard input; a NumPy .npy/.npz or "
                              "MATLAB .mat (v5, v7.3) array of rotations; or marker trajectories "
                              "(.c3d, .trc, CSV of NAME_x,NAME_y,NAME_z columns), fitted into one "
                              "rotation per frame"),
               "the input file")
      ->required();
}

void add_input_options(CLI::App& cmd, InputOptions& options) {
  add_input_file(cmd, options.path);
  add_table_options(cmd, request::read_option_table(), options.read);
}

void add_marker_options(CLI::App& cmd, io::ReadOptions& read) {
  add_table_options(cmd, request::read_option_table(), read,
                    {{"markers", "marker_reference", "relative_to", "allow_nonrigid"},
                     {{"marker_reference", "--reference"}}});
}

void print_warnings(const io::ReadResult& result) {
  for (const std::string& w : result.warnings) std::cerr << "rotavg: warning: " << w << '\n';
}

io::ReadResult load_input(const InputOptions& options) {
  io::ReadResult result = io::read_rotations(options.path, options.read);
  print_warnings(result);
  return result;
}

}  // namespace rotavg::cli
