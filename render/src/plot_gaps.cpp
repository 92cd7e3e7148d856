#include "plot_gaps.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace rotavg::render::detail {

double joined_step(const std::vector<double>& x) {
  std::vector<double> steps;
  steps.reserve(x.size());
  for (std::size_t i = 1; i < x.size(); ++i) {
    const double d = x[i] - x[i - 1];
    if (std::isfinite(d) && d > 0) steps.push_back(d);
  }
  if (steps.size() < 3) return std::numeric_limits<double>::infinity();
  const auto mid = steps.begin() + std::ptrdiff_t(steps.size() / 2);
  std::nth_element(steps.begin(), mid, steps.end());
  return 3 * *mid;
}

}  // namespace rotavg::render::detail
