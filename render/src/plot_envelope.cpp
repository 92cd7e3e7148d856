#include "plot_envelope.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rotavg::render::detail {
namespace {

void reset(Envelope& e, int columns) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  e.lo.assign(std::size_t(columns), inf);
  e.hi.assign(std::size_t(columns), -inf);
  e.count.assign(std::size_t(columns), 0);
  e.first.assign(std::size_t(columns), 0);
  e.last.assign(std::size_t(columns), 0);
  e.first_y.assign(std::size_t(columns), 0);
  e.last_y.assign(std::size_t(columns), 0);
}

}  // namespace

int envelope_column(double x, double x0, double x1, int columns) {
  const int c = int((x - x0) / (x1 - x0) * columns);
  return std::clamp(c, 0, columns - 1);  // x1 itself, and rounding at the ends
}

SelectionEnvelopes column_envelopes(const std::vector<double>& x, const std::vector<double>& y,
                                    const std::vector<std::uint8_t>& selected, double x0, double x1,
                                    int columns) {
  SelectionEnvelopes out;
  reset(out.selected, columns);
  if (!selected.empty()) reset(out.excluded, columns);
  const std::size_t n = std::min(x.size(), y.size());
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = x[i], yi = y[i];
    // Also false for NaN.
    if (!(xi >= x0 && xi <= x1) || !std::isfinite(yi)) continue;
    const int c = envelope_column(xi, x0, x1, columns);
    Envelope& e = selected.empty() || selected[i] ? out.selected : out.excluded;
    const auto k = std::size_t(c);
    if (e.count[k]++ == 0) {
      e.first[k] = i;
      e.first_y[k] = yi;
    }
    e.last[k] = i;
    e.last_y[k] = yi;
    e.lo[k] = std::min(e.lo[k], yi);
    e.hi[k] = std::max(e.hi[k], yi);
  }
  return out;
}

}  // namespace rotavg::render::detail
