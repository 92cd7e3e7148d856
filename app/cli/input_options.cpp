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

namespace {

// "lines 62, 63, 64, 65, 66, ...": the first lines kept of `count` dropped.
std::string line_list(const std::vector<long>& lines, std::size_t count) {
  std::string text = lines.size() == 1 ? "line " : "lines ";
  for (std::size_t i = 0; i < lines.size(); ++i) text += (i ? ", " : "") + std::to_string(lines[i]);
  return text + (count > lines.size() ? ", ..." : "");
}

}  // namespace

void print_warnings(const io::ReadResult& result) {
  for (const std::string& w : result.warnings) std::cerr << "rotavg: warning: " << w << '\n';
  const io::DroppedRows& d = result.dropped;
  if (d.missing > 0)
    std::cerr << "rotavg: " << result.path << ": dropped " << d.missing
              << (d.missing == 1 ? " row" : " rows") << " with a missing cell (--drop-missing), "
              << line_list(d.missing_lines, d.missing) << '\n';
  if (d.invalid > 0)
    std::cerr << "rotavg: " << result.path << ": dropped " << d.invalid
              << (d.invalid == 1 ? " row" : " rows") << " that are not rotations (--skip-invalid), "
              << line_list(d.invalid_lines, d.invalid) << '\n';
}

io::ReadResult load_input(const InputOptions& options) {
  io::ReadResult result = io::read_rotations(options.path, options.read);
  print_warnings(result);
  return result;
}

}  // namespace rotavg::cli
