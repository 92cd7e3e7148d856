#include "cli/render/plot_spec.hpp"

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "cli/commands.hpp"
#include "rotavg/core/methods.hpp"
#include "rotavg/render/sample_series.hpp"

namespace rotavg::cli::plot_spec {
namespace {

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

// The method's average, or UsageError saying why there is none.
MethodResult method_average(const std::string& id, const RotationSet& set) {
  MethodResult r = average(id, set);
  if (r.status == Status::failed)
    throw UsageError("--y: the " + id + " average failed: " + r.message);
  return r;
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
  render::SeriesY y;
  MethodResult average;  // of angle_about_method and residual
  switch (spec.kind) {
    case YSpec::Kind::angle:
      break;
    case YSpec::Kind::angle_about_axis:
      y.kind = render::SeriesY::Kind::angle_about;
      y.axis = spec.axis;
      break;
    case YSpec::Kind::angle_about_method:
    case YSpec::Kind::residual:
      average = method_average(spec.method, set);
      y.kind = spec.kind == YSpec::Kind::residual ? render::SeriesY::Kind::residual
                                                  : render::SeriesY::Kind::angle_about;
      y.method = &average;
      break;
  }
  try {
    return render::sample_series(
        set, x == XKind::time ? render::SeriesX::time : render::SeriesX::index, y);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--y ") + e.what());
  }
}

}  // namespace rotavg::cli::plot_spec
