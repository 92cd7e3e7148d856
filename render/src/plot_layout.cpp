#include "plot_layout.hpp"

#include <algorithm>
#include <cmath>

namespace rotavg::render::detail {

PlotLayout plot_layout(int width, int height, bool has_title, double scale) {
  PlotLayout l;
  l.scale = scale > 0 ? scale : std::clamp(std::min(width / 800.0, height / 500.0), 0.4, 6.0);
  const auto px = [&](double v) { return std::max(1, int(std::lround(v * l.scale))); };
  l.tick_font = px(13);
  l.label_font = px(15);
  l.title_font = px(17);
  // Room for tick labels such as "-0.75" and the rotated axis title.
  const int left = px(78), right = px(30);
  const int bottom = px(58), top = has_title ? px(44) : px(18);
  l.left = std::min(left, width / 3);
  l.bottom = std::min(bottom, height / 3);
  l.width = std::max(1, width - l.left - std::min(right, width / 6));
  l.height = std::max(1, height - l.bottom - std::min(top, height / 4));
  return l;
}

void fit_left_labels(PlotLayout& l, std::size_t chars, int width) {
  // plot_layout's margin holds labels such as "-0.75"; each character more
  // takes about 0.64 em (DejaVu Sans digits).
  constexpr std::size_t kHeld = 5;
  if (chars <= kHeld) return;
  const double more = 0.64 * double(chars - kHeld) * l.tick_font;
  const int left = std::min(l.left + int(std::ceil(more)), width / 3);
  if (left <= l.left) return;
  l.width = std::max(1, l.width - (left - l.left));
  l.left = left;
}

DataRange finite_range(const std::vector<double>& values) {
  DataRange out;
  double lo = 0, hi = 0;
  for (const double v : values) {
    if (!std::isfinite(v)) continue;
    if (!out.found) lo = hi = v;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
    out.found = true;
  }
  // Equal values, or equal but for rounding (case 1's twists, 23.40184 deg
  // each, differ by 1e-14): the constant they are, +-0.5. Else at least 1e-4
  // of their size wide, so that tick labels stay short.
  const double size = std::max(std::abs(lo), std::abs(hi)), mid = 0.5 * (lo + hi);
  if (!(hi - lo > 1e-9 * size))
    out.range = Range{mid - 0.5, mid + 0.5};
  else if (hi - lo < 1e-4 * size)
    out.range = Range{mid - 0.5e-4 * size, mid + 0.5e-4 * size};
  else
    out.range = Range{lo, hi};
  return out;
}

Range padded(Range r, double fraction) {
  const double pad = (r.max - r.min) * fraction;
  return {r.min - pad, r.max + pad};
}

Range rounded_out(Range r, double fraction) {
  const double width = r.max - r.min;
  if (!(width > 0) || !std::isfinite(width)) return r;
  const double raw = width / 6, power = std::pow(10.0, std::floor(std::log10(raw)));
  double step = 10 * power;
  for (const double m : {1.0, 2.0, 5.0})
    if (m * power >= raw) {
      step = m * power;
      break;
    }
  const double lo = std::floor(r.min / step) * step, hi = std::ceil(r.max / step) * step;
  if (r.min - lo <= fraction * width) r.min = lo;
  if (hi - r.max <= fraction * width) r.max = hi;
  return r;
}

std::size_t finite_pairs(const std::vector<double>& x, const std::vector<double>& y) {
  std::size_t n = 0;
  for (std::size_t i = 0; i < std::min(x.size(), y.size()); ++i)
    n += std::isfinite(x[i]) && std::isfinite(y[i]);
  return n;
}

}  // namespace rotavg::render::detail
