// Parsing and checks of `rotavg render`'s option values. Each throws
// std::invalid_argument with a message naming the option.
#pragma once

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "rotavg/core/rotation.hpp"
#include "rotavg/render/snapshot.hpp"

namespace rotavg::cli::render_args {

struct Figure {
  render::FigureFormat format = render::FigureFormat::png;
  std::string rotation_format;  // empty: as --format was not given for it
};
// Sorts the --format values into a figure format and a rotation format;
// without a figure format, uses OUT's extension (png when unknown).
Figure figure_format(const std::vector<std::string>& values, const std::string& output);

std::pair<int, int> parse_size(const std::string& text);          // "WxH"
std::vector<std::string> parse_methods(const std::string& text);  // also "none" and ""

struct Camera {
  Vec3 position, focal, up;
};
Camera parse_camera(const std::string& text);  // nine comma-separated numbers

// --lens, how --camera projects: perspective:DEG (the vertical view angle,
// above 0 and below 180) or parallel:H (the half-height of the view, in the
// figure's units, above 0 and at most 1e6).
struct Lens {
  bool parallel = false;
  double value = 30;
};
Lens parse_lens(const std::string& text);

// OUT must be something io::OutputFile writes: a file in an existing,
// writable directory, a link to one, a FIFO or a character device, and no
// file the command reads (io::protect_input).
void check_output(const std::string& path);

// With --reference: OUT must be a PNG file that can be read back (not
// standard output, a FIFO or a device), with OUT.diff.png writable next to it,
// and neither of them the reference.
void check_reference_output(const std::string& output, render::FigureFormat format,
                            const std::string& reference);

// The default title of a figure of FILE's `count` rotations: "pendulum.csv
// (2093 rotations)", "standard input (1 rotation)".
// "FILE (N rotations)", or "FILE (K of N rotations)" for a selection.
std::string default_title(const std::string& path, std::size_t count, std::size_t total);

// The --title text, unless it is not UTF-8 or holds a control character.
std::string check_title(const std::string& title);

}  // namespace rotavg::cli::render_args
