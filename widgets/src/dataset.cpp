#include "rotavg/widgets/dataset.hpp"

#include <cstdio>

#include "rotavg/core/angles.hpp"
#include "rotavg/core/io/rotation_format.hpp"

namespace rotavg::widgets {

namespace {

// The values, six digits each, ", " between and "; " after every `row`.
std::string join(const double* values, int n, int row) {
  std::string out;
  char buf[32];
  for (int k = 0; k < n; ++k) {
    std::snprintf(buf, sizeof buf, "%.6g", values[k] == 0.0 ? 0.0 : values[k]);  // no "-0"
    if (k > 0) out += k % row == 0 ? "; " : ", ";
    out += buf;
  }
  return out;
}
}  // namespace

std::string format_input(const Quat& q, const std::string& format, bool degrees) {
  const io::RotationFormat f =
      io::parse_rotation_format(format).value_or(io::canonical_format(io::RotationKind::quat));
  double v[9];
  const int n = io::rotation_components(f, q, v);
  if (degrees && io::has_angles(f.kind)) {
    // Axis-angle's angle is its last column; the others are all angles.
    for (int k = f.kind == io::RotationKind::axis_angle ? 3 : 0; k < n; ++k) v[k] *= kDegPerRad;
  }
  if (f.kind == io::RotationKind::matrix) return "[" + join(v, n, 3) + "]";
  return join(v, n, n);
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
