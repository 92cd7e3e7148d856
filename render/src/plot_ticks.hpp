// Tick marks at round values (multiples of 1, 2 or 5 times a power of ten),
// as many as fit without their labels touching: VTK's own choice crowds the
// labels of a wide axis ("100012001400"). Internal to rotavg::render.
#pragma once

#include <string>
#include <vector>

#include "plot_layout.hpp"

namespace rotavg::render::detail {

struct Ticks {
  std::vector<double> at;
  std::vector<std::string> labels;  // "0.5", "-10": as many decimals as the step needs
};

// Ticks in `r` on an axis `length_px` long whose labels, in a font of
// `font_px`, are side by side (a horizontal axis: each needs its width) or
// stacked (a vertical one: each needs its height). `whole`: steps of 1 or more.
Ticks round_ticks(Range r, double length_px, double font_px, bool side_by_side, bool whole = false);

}  // namespace rotavg::render::detail
