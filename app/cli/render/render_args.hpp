// Parsing and checks of `rotavg render`'s option values. Each throws
// std::invalid_argument with a message naming the option.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "rotavg/core/rotation.hpp"
#include "rotavg/render/snapshot.hpp"

namespace rotavg::cli::render_args {

struct Figure {
  render::Format format = render::Format::png;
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

// OUT must name a file in an existing, writable directory.
void check_output(const std::string& path);

}  // namespace rotavg::cli::render_args
