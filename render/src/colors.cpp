// Method colours (3:1 on white, colour-blind safe) and the cloud's colour map.
#include <stdexcept>
#include <string>

#include "rotavg/render/scene.hpp"
#include "scene_actors.hpp"

namespace rotavg::render {

namespace {
constexpr Rgb hex(unsigned v) {
  return {((v >> 16) & 0xff) / 255.0, ((v >> 8) & 0xff) / 255.0, (v & 0xff) / 255.0};
}
}  // namespace

Rgb method_color(std::string_view id) {
  // Okabe & Ito (2008) where those reach 3:1 on white, the rest chosen to
  // stay apart under deuteranopia, protanopia and tritanopia
  // (tests/render/palette_test.cpp); the two Euclidean methods share a hue
  // family because they coincide whenever det > 0.
  if (id == "eu-svd") return hex(0x0072B2);      // blue
  if (id == "eu-pd") return hex(0x2396FF);       // azure (not Okabe-Ito's sky blue: 2.3:1)
  if (id == "ri-m") return hex(0x009E73);        // bluish green
  if (id == "ri-rv") return hex(0xD55E00);       // vermillion
  if (id == "qaa") return hex(0xCC79A7);         // reddish purple
  if (id == "rva") return hex(0x64964B);         // leaf green (not the orange: 2.3:1)
  if (id == "ri-l1") return hex(0x000000);       // black
  if (id == "ri-trim") return hex(0xEB3CF0);     // magenta (not the yellow: 1.3:1)
  if (id == "hinge-axis") return hex(0x882255);  // wine (Tol), a line only
  return hex(0x999999);
}

Rgb cloud_color() { return hex(0x5A5A5A); }
// Light enough to read as "not part of it" next to any colour map entry.
Rgb excluded_color() { return hex(0xA8A8A8); }

ColorBy parse_color_by(std::string_view text, std::string* residual_method) {
  if (text == "angle") return ColorBy::angle;
  if (text == "index") return ColorBy::index;
  if (text == "none") return ColorBy::none;
  const std::string_view prefix = "residual:";
  if (text.substr(0, prefix.size()) == prefix) {
    const std::string id(text.substr(prefix.size()));
    if (!find_method(id)) throw std::invalid_argument("unknown method '" + id + "' in residual:ID");
    if (residual_method) *residual_method = id;
    return ColorBy::residual;
  }
  throw std::invalid_argument("unknown colouring '" + std::string(text) +
                              "' (expected angle, residual:ID, index or none)");
}

namespace detail {

// Viridis (van der Walt & Smith), sampled at nine stops: perceptually uniform
// and readable by colour-blind readers and in grey scale.
vtkSmartPointer<vtkLookupTable> make_colormap(double lo, double hi) {
  static const unsigned stops[] = {0x440154, 0x472D7B, 0x3B528B, 0x2C728E, 0x21918C,
                                   0x28AE80, 0x5EC962, 0xADDC30, 0xFDE725};
  constexpr int n = 256, m = sizeof(stops) / sizeof(stops[0]);
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  lut->SetNumberOfTableValues(n);
  for (int i = 0; i < n; ++i) {
    const double t = double(i) / (n - 1) * (m - 1);
    const int k = t >= m - 1 ? m - 2 : int(t);
    const double f = t - k;
    const Rgb a = hex(stops[k]), b = hex(stops[k + 1]);
    lut->SetTableValue(i, a.r + f * (b.r - a.r), a.g + f * (b.g - a.g), a.b + f * (b.b - a.b), 1.0);
  }
  lut->SetTableRange(lo, hi);
  lut->Build();
  return lut;
}

}  // namespace detail
}  // namespace rotavg::render
