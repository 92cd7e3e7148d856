// `rotavg plot`'s --x and --y: what goes on each axis, parsed, and the
// values they give for a data set. Parsing throws std::invalid_argument with
// a message naming the option; plot_series throws UsageError when a method's
// average gives no axis.
#pragma once

#include <string>

#include "rotavg/core/rotation.hpp"
#include "rotavg/core/rotation_set.hpp"
#include "rotavg/render/plot.hpp"

namespace rotavg::cli::plot_spec {

enum class XKind { time, index };
XKind parse_x(const std::string& text);  // "time" or "index"

struct YSpec {
  enum class Kind { angle, angle_about_axis, angle_about_method, residual } kind = Kind::angle;
  Vec3 axis = Vec3::UnitX();  // angle_about_axis: unit
  std::string method;         // angle_about_method, residual: a method id
};
// "angle", "angle-about:X,Y,Z", "angle-about:METHOD", "residual:METHOD".
YSpec parse_y(const std::string& text);

// x and y of every sample of `set`, with the axis titles (units included);
// the title and selection are the caller's (render::sample_series).
render::PlotSeries plot_series(const RotationSet& set, XKind x, const YSpec& y);

}  // namespace rotavg::cli::plot_spec
