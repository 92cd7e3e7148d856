#include "plot_ticks.hpp"

#include <algorithm>
#include <cmath>

#include "number_text.hpp"

namespace rotavg::render::detail {
namespace {

std::string label(double v, int decimals) {
  std::string s = fixed(v, decimals);
  if (s.find_first_not_of("-0.") == std::string::npos) s = "0";  // not "-0" or "0.00"
  return s;
}

Ticks ticks_with_step(Range r, double step, int decimals) {
  Ticks t;
  const double first = std::ceil(r.min / step - 1e-9) * step;
  for (int k = 0;; ++k) {
    const double v = first + k * step;
    if (v > r.max + 1e-9 * step || k > 1000) break;
    t.at.push_back(v);
    t.labels.push_back(label(v, decimals));
  }
  return t;
}

}  // namespace

Ticks round_ticks(Range r, double length_px, double font_px, bool side_by_side, bool whole) {
  const double width = r.max - r.min;
  if (!(width > 0) || !std::isfinite(width)) return {};
  // From a step of about a hundredth of the range upwards, the first whose
  // labels fit.
  int exponent = int(std::floor(std::log10(width / 100)));
  if (whole) exponent = std::max(exponent, 0);
  for (int tries = 0; tries < 12; ++tries, ++exponent) {
    const double power = std::pow(10.0, exponent);
    for (const double m : {1.0, 2.0, 5.0}) {
      const double step = m * power;
      const Ticks t = ticks_with_step(r, step, std::max(0, -exponent));
      std::size_t chars = 1;
      for (const auto& l : t.labels) chars = std::max(chars, l.size());
      // DejaVu Sans digits are about 0.64 em wide; a gap of 1.5 em between labels.
      const double needed = side_by_side ? (0.64 * double(chars) + 1.5) * font_px : 2.4 * font_px;
      if (step / width * length_px >= needed) return t;
    }
  }
  return ticks_with_step(r, width, 0);
}

}  // namespace rotavg::render::detail
