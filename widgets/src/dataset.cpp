#include "rotavg/widgets/dataset.hpp"

#include <cstdio>

#include "rotavg/core/angles.hpp"
#include "rotavg/core/euler.hpp"
#include "rotavg/core/rotation.hpp"

namespace rotavg::widgets {

namespace {

std::string join(std::initializer_list<double> values) {
  std::string out;
  char buf[32];
  for (double v : values) {
    std::snprintf(buf, sizeof buf, "%.6g", v == 0.0 ? 0.0 : v);  // no "-0"
    if (!out.empty()) out += ", ";
    out += buf;
  }
  return out;
}
}  // namespace

std::string format_input(const Quat& q, const std::string& format, bool degrees) {
  const double a = degrees ? kDegPerRad : 1.0;
  if (format == "quat-wxyz") return join({q.w(), q.x(), q.y(), q.z()});
  if (format == "quat-xyzw") return join({q.x(), q.y(), q.z(), q.w()});
  if (format == "rotvec") {
    const Vec3 v = rotvec_from_quat(q) * a;
    return join({v.x(), v.y(), v.z()});
  }
  if (format == "axis-angle") {
    const AxisAngle aa = axis_angle_from_quat(q);
    return join({aa.axis.x(), aa.axis.y(), aa.axis.z(), aa.angle * a});
  }
  if (format == "matrix") {
    const Mat3 m = matrix_from_quat(q);
    return "[" + join({m(0, 0), m(0, 1), m(0, 2)}) + "; " + join({m(1, 0), m(1, 1), m(1, 2)}) +
           "; " + join({m(2, 0), m(2, 1), m(2, 2)}) + "]";
  }
  if (format.rfind("euler-", 0) == 0) {
    if (const auto seq = parse_euler_sequence(format.substr(6))) {
      const Vec3 e = euler_from_quat(q, *seq) * a;
      return join({e.x(), e.y(), e.z()});
    }
  }
  return join({q.w(), q.x(), q.y(), q.z()});
}

std::optional<OutlierFlags> outlier_flags_of(const RotationSet& set,
                                             const std::vector<MethodResult>& results, double level,
                                             std::string& note) {
  try {
    return flag_outliers(set, level, {}, results);
  } catch (const std::exception& e) {
    note = std::string("no outlier flags: ") + e.what();
    return std::nullopt;
  }
}

}  // namespace rotavg::widgets
