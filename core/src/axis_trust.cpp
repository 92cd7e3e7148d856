#include "rotavg/core/axis_trust.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "confidence/confidence_impl.hpp"
#include "rotavg/core/angles.hpp"
#include "rotavg/core/confidence.hpp"

namespace rotavg {
namespace {

constexpr double kFloorRatio = 1e-3;  // as the outlier flags' kDegenerateRatio
constexpr double kLevel = 0.95;

}  // namespace

AxisTrust axis_trust(const MethodResult& r, const RotationSet& set) {
  AxisTrust t;
  if (r.status == Status::failed || r.axis_only || set.size() == 0) return t;
  const Vec3 phi = rotvec_from_quat(r.rotation);  // Eq. 17
  t.angle = phi.norm();
  // The region asked for, else the method's own asymptotic 95% region (confidence.hpp).
  std::optional<Confidence> region = r.confidence;
  if (!region) {
    ConfidenceOptions options;
    options.level = kLevel;
    region = detail::asymptotic_region(r.id, set, r.rotation, options).region;
  }
  if (region) {
    t.half_width = 0.5 * (region->angle_high - region->angle_low);
    t.defined = region->angle_low > 0;  // the angle interval does not reach 0
    return t;
  }
  const double n = detail::effective_sample_count(set);
  if (!(n > 3)) return t;  // too few samples for the floor: left as it is
  const Dispersion d = dispersion(set, r.rotation);
  const double largest = d.std_dev(0);
  if (!(largest > 0)) return t;  // samples that coincide: any angle is one
  Vec3 var;
  for (int k = 0; k < 3; ++k) var(k) = std::pow(std::max(d.std_dev(k), kFloorRatio * largest), 2);
  const Mat3 inverse = d.axes * (n * var.cwiseInverse()).asDiagonal() * d.axes.transpose();
  const double t2 = detail::hotelling_quantile(kLevel, 3, n);
  t.half_width = std::sqrt(t2 * var(0) / n);
  t.defined = phi.dot(inverse * phi) > t2;
  return t;
}

std::string undefined_axis_caveat(const AxisTrust& t) {
  char text[200];
  std::snprintf(text, sizeof text,
                "the average is the identity within its 95%% interval (%.2g\xC2\xB0 \xC2\xB1 "
                "%.2g\xC2\xB0): its axis is undefined; use hinge-axis for the axis of a swing",
                to_degrees(t.angle), to_degrees(t.half_width));
  return text;
}

void mark_undefined_axes(std::vector<MethodResult>& results, const RotationSet& set) {
  for (MethodResult& r : results) {
    if (r.axis_undefined) continue;  // marked already
    const AxisTrust t = axis_trust(r, set);
    r.axis_undefined = !t.defined;
    if (t.defined) continue;
    const std::string caveat = undefined_axis_caveat(t);
    r.warnings.push_back(caveat);
    r.message += (r.message.empty() ? "" : "; ") + caveat;
  }
}

}  // namespace rotavg
