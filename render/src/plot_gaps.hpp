// Where a plotted series has gaps: a capture with frames missing (pendulum.csv
// keeps one half of each swing) is drawn as separate runs, not bridged by a
// straight line across the missing time. Internal to rotavg::render.
#pragma once

#include <vector>

namespace rotavg::render::detail {

// The longest step in x between neighbouring samples (in data order) that the
// line still joins: 3 times the median positive step (a dropped frame or two
// stays joined); infinity when there are fewer than 3 steps.
double joined_step(const std::vector<double>& x);

}  // namespace rotavg::render::detail
