#include "rotavg/render/sample_series.hpp"

#include <cstdio>
#include <stdexcept>

#include "rotavg/core/angles.hpp"
#include "rotavg/core/rotation.hpp"
#include "rotavg/core/sample_residual.hpp"

namespace rotavg::render {
namespace {

std::string axis_text(const Vec3& a) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.3g, %.3g, %.3g)", a.x(), a.y(), a.z());
  return buf;
}

Vec3 method_axis(const MethodResult& m) {
  const std::optional<Vec3> axis = result_axis(m);
  if (!axis)
    throw std::invalid_argument("angle-about:" + m.id + ": the " + m.id +
                                " average is the identity, which has no axis");
  return *axis;
}

}  // namespace

PlotSeries sample_series(const RotationSet& set, SeriesX x, const SeriesY& spec) {
  PlotSeries s;
  const std::size_t n = set.size();
  const bool times = x == SeriesX::time && !set.times.empty();
  s.x.resize(n);
  for (std::size_t i = 0; i < n; ++i) s.x[i] = times ? set.time(i) : double(i);
  s.x_label = times ? "time (s)" : "sample index";
  s.x_whole = !times;
  s.y.resize(n);
  switch (spec.kind) {
    case SeriesY::Kind::angle:
      for (std::size_t i = 0; i < n; ++i) s.y[i] = rotation_angle(set.rotations[i]) * kDegPerRad;
      s.y_label = "rotation angle (°)";
      break;
    case SeriesY::Kind::angle_about: {
      const Vec3 axis = spec.method ? method_axis(*spec.method) : spec.axis;
      s.y_label = spec.method ? "angle about the " + spec.method->id + " axis (°)"
                              : "angle about " + axis_text(axis) + " (°)";
      // The twist of a swing-twist decomposition: the pendulum angle.
      for (std::size_t i = 0; i < n; ++i) s.y[i] = twist_angle(set.rotations[i], axis) * kDegPerRad;
      break;
    }
    case SeriesY::Kind::residual:
      if (!spec.method) throw std::invalid_argument("residual: no method given");
      for (std::size_t i = 0; i < n; ++i)
        s.y[i] = sample_residual(*spec.method, set.rotations[i]) * kDegPerRad;
      s.y_label = "distance to the " + spec.method->id + " average (°)";
      break;
  }
  return s;
}

}  // namespace rotavg::render
