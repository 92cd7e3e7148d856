// What figure to draw, as a value: size, methods, view or camera and lens,
// title, backend, point limit. Its one option table makes `rotavg render`'s
// and `plot`'s flags and the argv the window hands to rotavg-render (as
// core/request does for the analysis, and display_options.hpp for the look).
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "rotavg/core/request/option_table.hpp"
#include "rotavg/core/rotation.hpp"

namespace rotavg::render {

struct FigureRequest {
  std::string size = "1600x1200";    // --size WxH, pixels (points for PDF and EPS)
  std::string methods = "all";       // --methods: ids, all or none
  std::string view = "iso";          // --view, unless --camera is given
  std::string camera;                // --camera P,F,U; "": from --view
  std::string lens;                  // --lens KIND:N, with --camera; "": perspective:30
  std::optional<std::string> title;  // --title; none: the file name and count
  std::string backend = "osmesa";    // --backend
  std::size_t max_points = 0;        // --max-points; 0: every sample is drawn
};

// The table: key, flag, placeholder, help, text form; `set` checks the value
// and throws std::invalid_argument naming the flag.
const request::OptionTable<FigureRequest>& figure_option_table();

// The checked meanings of the texts (each throws std::invalid_argument
// naming its flag).
std::pair<int, int> parse_size(const std::string& text);          // "WxH"
std::vector<std::string> parse_methods(const std::string& text);  // also "none" and ""
struct Camera {
  Vec3 position, focal, up;
};
Camera parse_camera(const std::string& text);   // nine comma-separated numbers
std::string camera_text(const Camera& camera);  // what parse_camera reads back, bit for bit
// --lens: perspective:DEG (the vertical view angle, 0 < DEG < 180) or
// parallel:H (the half-height of the view in the figure's units, 0 < H <= 1e6).
struct Lens {
  bool parallel = false;
  double value = 30;
};
Lens parse_lens(const std::string& text);
std::string lens_text(const Lens& lens);
// The title, unless it is not UTF-8 or holds a control character.
std::string check_title(const std::string& title);

}  // namespace rotavg::render
