// The figure request's one option table and the checks of its values.
#include "rotavg/render/figure_request.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>

#include "rotavg/core/methods.hpp"
#include "rotavg/core/request/whole_number.hpp"
#include "rotavg/core/text.hpp"
#include "rotavg/render/snapshot.hpp"
#include "views.hpp"

namespace rotavg::render {

namespace {

using Table = request::OptionTable<FigureRequest>;

// Whole-string integer in [min_snapshot_size, max_snapshot_size].
int parse_dimension(const std::string& text, const std::string& whole) {
  // Digits only (strtol would take blanks, a sign and overflow quietly).
  const bool digits = !text.empty() && text.size() <= 9 &&
                      text.find_first_not_of("0123456789") == std::string::npos;
  const long v = digits ? std::strtol(text.c_str(), nullptr, 10) : -1;
  if (v < min_snapshot_size || v > max_snapshot_size)
    throw std::invalid_argument("--size " + whole + ": each side must be a whole number from " +
                                std::to_string(min_snapshot_size) + " to " +
                                std::to_string(max_snapshot_size));
  return static_cast<int>(v);
}

// `check` with its refusal prefixed by "FLAG VALUE: ".
template <typename Check>
auto prefixed(std::string flag, Check check) {
  return [flag, check](const std::string& v) {
    try {
      check(v);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(flag + " " + v + ": " + e.what());
    }
  };
}

// A text field whose value `check` (a parse, its result unused) accepts.
template <typename Parse>
request::Option<FigureRequest> checked(std::string key, std::string flag, std::string type,
                                       std::string help, std::string FigureRequest::*field,
                                       Parse parse) {
  return request::value_option<FigureRequest>(
      std::move(key), std::move(flag), std::move(type), std::move(help),
      [field](const FigureRequest& r) { return r.*field; },
      [field, parse](FigureRequest& r, const std::string& v) {
        parse(v);
        r.*field = v;
      });
}

Table make_table() {
  Table t;
  t.push_back(checked("size", "--size", "WxH",
                      "Image size WxH in pixels (points for PDF and EPS): 16 to 8192 per "
                      "side, at most 4096x4096 in all",
                      &FigureRequest::size, parse_size));
  t.push_back(checked("methods", "--methods", "IDS", "Comma-separated method ids, all, or none",
                      &FigureRequest::methods, parse_methods));
  t.push_back(checked("view", "--view", "VIEW", "Named view: iso, +x, -x, +y, -y, +z, -z",
                      &FigureRequest::view,
                      prefixed("--view", [](const std::string& v) { detail::view_direction(v); })));
  t.push_back(checked("camera", "--camera", "P,F,U",
                      "Explicit camera px,py,pz,fx,fy,fz,ux,uy,uz (position, focal point, up); "
                      "overrides --view",
                      &FigureRequest::camera, parse_camera));
  t.push_back(checked("lens", "--lens", "KIND:N",
                      "With --camera: perspective:DEG, the vertical view angle (default 30), or "
                      "parallel:H, a parallel projection H high from the centre (the GUI's "
                      "exports give it)",
                      &FigureRequest::lens, parse_lens));
  auto title = request::value_option<FigureRequest>(
      "title", "--title", "TEXT", "Figure title, UTF-8 (default: the file name; '' for none)",
      [](const FigureRequest& r) { return r.title.value_or(""); },
      [](FigureRequest& r, const std::string& v) { r.title = check_title(v); });
  title.given = [](const FigureRequest& r) { return r.title.has_value(); };
  t.push_back(std::move(title));
  t.push_back(checked("backend", "--backend", "BACKEND",
                      "osmesa (no display needed) or x11 (off-screen X window; needs DISPLAY)",
                      &FigureRequest::backend,
                      prefixed("--backend", [](const std::string& v) { parse_backend(v); })));
  t.push_back(request::value_option<FigureRequest>(
      "max_points", "--max-points", "N",
      "Draw at most N samples (every k-th, evenly through the file; the legend says so): a "
      "vector figure of 10^6 dots runs to hundreds of MB. The averages are of all the samples "
      "(default: draw them all)",
      [](const FigureRequest& r) { return r.max_points ? std::to_string(r.max_points) : ""; },
      [](FigureRequest& r, const std::string& v) {
        const std::string refusal = "--max-points: expected a whole number of at least 1, not ";
        try {
          r.max_points = request::parse_whole_number(v, "--max-points", 1, request::kMaxSeed);
        } catch (const std::invalid_argument&) {
          throw std::invalid_argument(refusal + v);
        }
      }));
  return t;
}

}  // namespace

const Table& figure_option_table() {
  static const Table table = make_table();
  return table;
}

std::pair<int, int> parse_size(const std::string& text) {
  const auto x = text.find_first_of("xX");
  if (x == std::string::npos)
    throw std::invalid_argument("--size " + text + ": expected WxH, for example 1600x1200");
  const int width = parse_dimension(text.substr(0, x), text);
  const int height = parse_dimension(text.substr(x + 1), text);
  if (long(width) * long(height) > max_snapshot_pixels)
    throw std::invalid_argument("--size " + text + ": at most " +
                                std::to_string(max_snapshot_pixels) +
                                " pixels in all (4096x4096, or e.g. 8192x2048)");
  return {width, height};
}

std::vector<std::string> parse_methods(const std::string& text) {
  if (text.empty() || text == "none") return {};
  try {
    return parse_method_list(text);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--methods: ") + e.what());
  }
}

Camera parse_camera(const std::string& text) {
  double v[9];
  const char* p = text.c_str();
  for (int i = 0; i < 9; ++i) {
    char* end = nullptr;
    v[i] = std::strtod(p, &end);
    const bool last = i == 8;
    if (end == p || !std::isfinite(v[i]) || (last ? *end != '\0' : *end != ','))
      throw std::invalid_argument("--camera " + text +
                                  ": expected nine finite numbers px,py,pz,fx,fy,fz,ux,uy,uz");
    p = end + 1;
  }
  return {Vec3(v[0], v[1], v[2]), Vec3(v[3], v[4], v[5]), Vec3(v[6], v[7], v[8])};
}

std::string camera_text(const Camera& camera) {
  std::string text;
  for (const Vec3* v : {&camera.position, &camera.focal, &camera.up})
    for (int i = 0; i < 3; ++i) text += (text.empty() ? "" : ",") + exact_number((*v)[i]);
  return text;
}

Lens parse_lens(const std::string& text) {
  const auto colon = text.find(':');
  const std::string kind = text.substr(0, colon);
  Lens lens;
  lens.parallel = kind == "parallel";
  char* end = nullptr;
  const char* number = colon == std::string::npos ? "" : text.c_str() + colon + 1;
  lens.value = std::strtod(number, &end);
  const bool read = end != number && *end == '\0' && std::isfinite(lens.value);
  const bool valid =
      lens.parallel ? lens.value > 0 && lens.value <= 1e6 : lens.value > 0 && lens.value < 180;
  if ((kind != "perspective" && !lens.parallel) || !read || !valid)
    throw std::invalid_argument(
        "--lens " + text +
        ": expected perspective:DEG (0 < DEG < 180) or parallel:H (0 < H <= 1e6)");
  return lens;
}

std::string lens_text(const Lens& lens) {
  return (lens.parallel ? "parallel:" : "perspective:") + exact_number(lens.value);
}

std::string check_title(const std::string& title) {
  if (const auto fault = find_text_fault(title))
    throw std::invalid_argument("--title: " + fault->what + " at byte " +
                                std::to_string(fault->offset) +
                                " (a title is UTF-8 text; line breaks and tabs are allowed)");
  return title;
}

}  // namespace rotavg::render
