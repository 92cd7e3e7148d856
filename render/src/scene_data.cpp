#include "scene_data.hpp"

#include <algorithm>
#include <cmath>

#include "rotavg/core/angles.hpp"

namespace rotavg::render::detail {

std::size_t SceneData::thinning_step() const {
  const std::size_t n = set->size();
  return options.max_points > 0 && n > options.max_points
             ? (n + options.max_points - 1) / options.max_points
             : 1;
}

std::size_t SceneData::crossing_step() const {
  if (outliers.size() <= kAlwaysCrossed) return 1;
  const std::size_t step =
      std::max(thinning_step(), (outliers.size() + kMostCrosses - 1) / kMostCrosses);
  // Never fewer than kAlwaysCrossed crosses.
  return std::min(step, outliers.size() / kAlwaysCrossed);
}

std::vector<std::size_t> SceneData::crossed_samples() const {
  if (!options.show_outliers || outliers.empty()) return {};
  std::vector<std::size_t> shown;
  for (std::size_t j = 0; j < outliers.size(); j += crossing_step()) shown.push_back(outliers[j]);
  return shown;
}

double SceneData::line_half_length() const {
  double r = radius;
  for (const auto& id : options.methods)
    if (const auto* m = result(id)) r = std::max(r, rotvec_from_quat(m->rotation).norm());
  return options.axis_length * std::max(r, 0.1 * kPi);
}

double SceneData::axes_half() const {
  if (options.show_ball) return kPi;
  return std::max(line_half_length(), radius);
}

std::array<double, 6> SceneData::bounds() const {
  const double h = std::max({line_half_length(), radius, axes_half()});
  return {-h, h, -h, h, -h, h};
}

std::array<double, 6> SceneData::fit_bounds() const {
  const double r = std::max({axes_half() * std::sqrt(3.0), line_half_length(), radius});
  const double h = r / std::sqrt(3.0);
  return {-h, h, -h, h, -h, h};
}

}  // namespace rotavg::render::detail
