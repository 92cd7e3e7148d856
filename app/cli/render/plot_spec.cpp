#include "cli/render/plot_spec.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "cli/commands.hpp"
#include "rotavg/core/methods.hpp"

namespace rotavg::cli::plot_spec {
namespace {

constexpr double kDegrees = 180.0 / M_PI;
constexpr const char* kYChoices = "angle, angle-about:X,Y,Z, angle-about:METHOD or residual:METHOD";

std::string known_methods() {
  std::string ids;
  for (const MethodInfo& m : method_catalog()) ids += (ids.empty() ? "" : ", ") + m.id;
  return ids;
}

std::string checked_method(const std::string& id, const std::string& whole) {
  if (!find_method(id))
    throw std::invalid_argument("--y " + whole + ": unknown method '" + id +
                                "' (known: " + known_methods() + ")");
  return id;
}

// Three comma-separated finite numbers, not all zero: the axis, normalised.
bool parse_axis(const std::string& text, Vec3& axis) {
  double v[3];
  std::size_t at = 0;
  for (int k = 0; k < 3; ++k) {
    const std::size_t end = k < 2 ? text.find(',', at) : text.size();
    if (end == std::string::npos) return false;
    const std::string part = text.substr(at, end - at);
    char* stop = nullptr;
    v[k] = std::strtod(part.c_str(), &stop);
    if (part.empty() || *stop != '\0' || !std::isfinite(v[k])) return false;
    at = end + 1;
  }
  axis = Vec3(v[0], v[1], v[2]);
  return true;
}

std::string axis_text(const Vec3& a) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.3g, %.3g, %.3g)", a.x(), a.y(), a.z());
  return buf;
}

// The method's average; its rotation, or UsageError saying why there is none.
Quat method_average(const std::string& id, const RotationSet& set) {
  const MethodResult r = average(id, set);
  if (r.status == Status::failed)
    throw UsageError("--y: the " + id + " average failed: " + r.message);
  return r.rotation;
}

}  // namespace

XKind parse_x(const std::string& text) {
  if (text == "time") return XKind::time;
  if (text == "index") return XKind::index;
  throw std::invalid_argument("--x " + text + ": unknown value (expected time or index)");
}

YSpec parse_y(const std::string& text) {
  YSpec y;
  if (text == "angle") return y;
  const std::string about = "angle-about:", residual = "residual:";
  if (text.rfind(about, 0) == 0) {
    const std::string arg = text.substr(about.size());
    if (arg.find(',') != std::string::npos) {
      if (!parse_axis(arg, y.axis))
        throw std::invalid_argument("--y " + text + ": the axis must be three numbers X,Y,Z");
      if (y.axis.norm() == 0 || !std::isfinite(y.axis.norm()))
        throw std::invalid_argument("--y " + text + ": the axis must not be zero");
      y.axis.normalize();
      y.kind = YSpec::Kind::angle_about_axis;
      return y;
    }
    y.method = checked_method(arg, text);
    y.kind = YSpec::Kind::angle_about_method;
    return y;
  }
  if (text.rfind(residual, 0) == 0) {
    y.method = checked_method(text.substr(residual.size()), text);
    y.kind = YSpec::Kind::residual;
    return y;
  }
  throw std::invalid_argument("--y " + text + ": unknown value (expected " + kYChoices + ")");
}

render::PlotSeries plot_series(const RotationSet& set, XKind x, const YSpec& spec) {
  render::PlotSeries s;
  const std::size_t n = set.size();
  const bool times = x == XKind::time && !set.times.empty();
  s.x.resize(n);
  for (std::size_t i = 0; i < n; ++i) s.x[i] = times ? set.time(i) : double(i);
  s.x_label = times ? "time (s)" : "sample index";
  s.x_whole = !times;
  s.y.resize(n);
  switch (spec.kind) {
    case YSpec::Kind::angle:
      for (std::size_t i = 0; i < n; ++i) s.y[i] = rotation_angle(set.rotations[i]) * kDegrees;
      s.y_label = "rotation angle (°)";
      break;
    case YSpec::Kind::angle_about_axis:
    case YSpec::Kind::angle_about_method: {
      Vec3 axis = spec.axis;
      s.y_label = "angle about " + axis_text(axis) + " (°)";
      if (spec.kind == YSpec::Kind::angle_about_method) {
        const AxisAngle aa = axis_angle_from_quat(method_average(spec.method, set));
        if (aa.angle == 0)
          throw UsageError("--y angle-about:" + spec.method + ": the " + spec.method +
                           " average is the identity, which has no axis");
        axis = aa.axis;
        s.y_label = "angle about the " + spec.method + " axis (°)";
      }
      for (std::size_t i = 0; i < n; ++i) s.y[i] = twist_angle(set.rotations[i], axis) * kDegrees;
      break;
    }
    case YSpec::Kind::residual: {
      const std::vector<double> r = residual_angles(set, method_average(spec.method, set));
      for (std::size_t i = 0; i < n; ++i) s.y[i] = r[i] * kDegrees;
      s.y_label = "distance to the " + spec.method + " average (°)";
      break;
    }
  }
  return s;
}

}  // namespace rotavg::cli::plot_spec
