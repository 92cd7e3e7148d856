// The series of the plot snapshot tests and the plot benchmark.
#pragma once

#include <cstddef>
#include <string>

#include "rotavg/render/plot.hpp"

namespace rotavg::render::testing {

// The simulated pendulum, both halves (4000 frames at 500 Hz): its angle
// about the known hinge axis against time, as the paper's Fig. 3 (right).
// `positive_selected`: only the frames with a positive angle are selected.
PlotSeries pendulum_series(bool positive_selected);

// `n` samples of a noisy decaying oscillation with a few isolated spikes (which
// an envelope must keep), deterministic; the first half selected when `half`.
PlotSeries large_series(std::size_t n, bool half);

// A short series (a line with markers), every third sample excluded.
PlotSeries small_series();

}  // namespace rotavg::render::testing
