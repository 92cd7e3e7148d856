#include "cli/input_options.hpp"

#include <algorithm>
#include <cctype>
#include <iostream>

#include "cli/commands.hpp"

namespace rotavg::cli {

void add_input_options(CLI::App& cmd, InputOptions& options) {
  read_as_data(
      cmd.add_option("FILE", options.path,
                     "Data set: CSV, TSV or whitespace-separated text, `#` comments, optional "
                     "header; `-` reads standard input; a NumPy .npy/.npz or MATLAB .mat (v5, "
                     "v7.3) array of rotations; or marker trajectories (.c3d, .trc, CSV of "
                     "NAME_x,NAME_y,NAME_z columns), fitted into one rotation per frame"),
      "the input file")
      ->required();
  const std::vector<std::string> formats = io::supported_formats();
  cmd.add_option("--format", options.read.format,
                 "Rotation format: auto (from the header names, or 9 columns: matrix, "
                 "3: rotvec), matrix (r11..r33 row-major), quat-wxyz, quat-xyzw, rotvec, "
                 "axis-angle (ax,ay,az,angle), euler-<seq> (12 sequences; upper case "
                 "euler-ZYX intrinsic, lower case euler-zyx extrinsic)")
      ->default_val("auto")
      ->type_name("FORMAT")
      ->transform(CLI::Validator(
          [formats](std::string& value) -> std::string {
            std::string low = value;  // only Euler sequences are case-sensitive
            for (char& c : low) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
            if (low.rfind("euler-", 0) != 0) value = low;
            if (std::find(formats.begin(), formats.end(), value) != formats.end()) return {};
            return "unknown format '" + value +
                   "' (auto, matrix, quat-wxyz, quat-xyzw, rotvec, axis-angle or euler-<seq> "
                   "such as euler-ZYX or euler-zyx)";
          },
          "", "format"));
  cmd.add_flag("--degrees", options.read.degrees,
               "Angles (euler-*, axis-angle, rotvec) are in degrees, not radians");
  cmd.add_option("--weights", options.read.weights_column,
                 "Column of non-negative sample weights: a header name or a 1-based number "
                 "(default: a column named weight or weights; none: unweighted); in a .mat "
                 "or .npz the name of a weight vector; of a marker file: fit (1/RMS^2 of each "
                 "frame's rigid fit) or none")
      ->type_name("COL");
  cmd.add_option("--label", options.read.label_column,
                 "Column of sample labels or times (default: a column named label or time); in a "
                 ".mat or .npz the name of a vector of times")
      ->type_name("COL");
  cmd.add_option("--time-column", options.read.time_column,
                 "Column of each sample's time in seconds, for --time: a header name or a "
                 "1-based number (default: a column named time or t; else frame, frame "
                 "numbers; none: no times, --time then uses the row index); a marker file "
                 "has its frame times")
      ->type_name("COL");
  cmd.add_option("--variable", options.read.variable,
                 "The .mat variable or .npz entry that holds the rotations (default: the only "
                 "one shaped 3x3xN, Nx3x3, Nx4, Nx3 or Nx9)")
      ->type_name("NAME");
  cmd.add_flag("--orthonormalize", options.read.orthonormalize,
               "Project matrices that are not orthonormal (beyond 1e-6) onto the nearest "
               "rotation instead of rejecting them");
  // `render` has a --reference of its own (the reference figure).
  add_marker_options(cmd, options.read, "--marker-reference");
}

void add_marker_options(CLI::App& cmd, io::ReadOptions& read, const std::string& reference_flag) {
  cmd.add_option("--markers", read.markers,
                 "Marker files: the markers of the rigid cluster, M1,M2,... (at least 3; "
                 "default: every marker of the file)")
      ->type_name("M1,M2,...");
  cmd.add_option(reference_flag, read.reference,
                 "Marker files: the reference shape of the fit, mean (generalised Procrustes: "
                 "the mean shape in the mean pose, so rotations are relative to the capture's "
                 "mean pose) or first (the first frame that sees every marker, in its pose)")
      ->type_name("SHAPE")
      ->check(CLI::IsMember({"mean", "first"}))
      ->capture_default_str();
}

io::ReadResult load_input(const InputOptions& options) {
  io::ReadResult result = io::read_rotations(options.path, options.read);
  for (const std::string& w : result.warnings) std::cerr << "rotavg: warning: " << w << '\n';
  return result;
}

}  // namespace rotavg::cli
