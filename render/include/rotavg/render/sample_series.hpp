// One value per sample against time or index: the series `rotavg plot` draws
// and the window's plot panel shows (the paper's Fig. 3, right: the pendulum
// angle about its axis against time). One function, so both show the same
// numbers under the same axis titles.
#pragma once

#include <string>

#include "rotavg/core/methods.hpp"
#include "rotavg/core/rotation_set.hpp"
#include "rotavg/render/plot.hpp"

namespace rotavg::render {

enum class SeriesX { time, index };

struct SeriesY {
  enum class Kind { angle, angle_about, residual } kind = Kind::angle;
  Vec3 axis = Vec3::UnitX();  // angle_about without a method: unit
  // angle_about: the axis of this average; residual: the distance to it (as
  // the sample table's residual column: sample_residual). Not failed.
  const MethodResult* method = nullptr;
};

// x (the time in seconds when x is time and the set has times, else the
// index) and y in degrees of every sample of `set`, with the axis titles;
// the title and selection are the caller's. Throws std::invalid_argument
// when y needs a method's axis and its average has none (the identity).
PlotSeries sample_series(const RotationSet& set, SeriesX x, const SeriesY& y);

}  // namespace rotavg::render
