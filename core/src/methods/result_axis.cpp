// The axis of any result, and the angles that compare axes: between methods'
// axes and the hinge-axis fit, and from the fitted axis to each sample.
#include <algorithm>
#include <cmath>

#include "methods/method_impl.hpp"
#include "methods/parallel_sum.hpp"
#include "rotavg/core/sample_residual.hpp"

namespace rotavg {

std::optional<Vec3> result_axis(const MethodResult& r) {
  if (r.status == Status::failed) return std::nullopt;
  if (r.axis_only) return r.axis_only;
  if (r.axis_undefined) return std::nullopt;  // an angle not told from 0 (axis_trust.hpp)
  const AxisAngle aa = axis_angle_from_quat(r.rotation);
  if (!(aa.angle > 0)) return std::nullopt;  // the identity has no axis
  return aa.axis;
}

// atan2 of |a x b| and |a . b|: accurate near 0 and pi/2, sign-free (lines).
double line_angle(const Vec3& a, const Vec3& b) {
  return std::atan2(a.cross(b).norm(), std::abs(a.dot(b)));
}

std::optional<double> angle_to_hinge_axis(const std::vector<MethodResult>& results,
                                          const MethodResult& result) {
  const MethodResult* hinge = find_result(results, "hinge-axis");
  if (!hinge) return std::nullopt;
  const std::optional<Vec3> a = result_axis(*hinge), b = result_axis(result);
  if (!a || !b) return std::nullopt;
  return line_angle(*a, *b);
}

// |(R - I) a| = 2 |v x a| for q = (w, v), the chord 2 sin(psi / 2) of the angle
// psi between a and R a; exact near the identity.
double axis_residual_angle(const Quat& q, const Vec3& axis) {
  return 2.0 * std::asin(std::min(1.0, q.vec().cross(axis).norm()));
}

double sample_residual(const MethodResult& r, const Quat& q) {
  return r.axis_only ? axis_residual_angle(q, *r.axis_only) : geodesic_distance(r.rotation, q);
}

std::vector<double> axis_residual_angles(const RotationSet& set, const Vec3& axis) {
  std::vector<double> angles(set.size());
  const long long n = static_cast<long long>(set.size());
  const Quat* q = set.rotations.data();
#pragma omp parallel for schedule(static) if (n >= (long long)detail::kParallelThreshold)
  for (long long i = 0; i < n; ++i) angles[i] = axis_residual_angle(q[i], axis);
  return angles;
}

}  // namespace rotavg
