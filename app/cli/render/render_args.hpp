// Checks of `rotavg render`'s and `plot`'s output options (the figure's own
// options are render::FigureRequest's table). Each throws
// std::invalid_argument with a message naming the option.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "rotavg/render/snapshot.hpp"

namespace rotavg::cli::render_args {

struct Figure {
  render::FigureFormat format = render::FigureFormat::png;
  std::string rotation_format;  // empty: as --format was not given for it
};
// Sorts the --format values into a figure format and a rotation format;
// without a figure format, uses OUT's extension (png when unknown).
Figure figure_format(const std::vector<std::string>& values, const std::string& output);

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

}  // namespace rotavg::cli::render_args
