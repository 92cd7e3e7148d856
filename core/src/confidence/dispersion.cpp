// The dispersion of a data set: the weighted covariance of its log residuals
// at the mean, S = sum w_i v_i v_i^T / sum w_i, in principal axes.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "confidence/confidence_impl.hpp"
#include "methods/method_impl.hpp"

namespace rotavg {

Dispersion dispersion(const RotationSet& set, const Quat& mean) {
  double scale = 0;  // weights divided by the largest: no overflow
  for (std::size_t i = 0; i < set.size(); ++i) scale = std::max(scale, set.weight(i));
  Mat3 s = Mat3::Zero();
  double sum_w = 0;
  for (std::size_t i = 0; i < set.size(); ++i) {
    const double w = set.weight(i) / scale;
    const Vec3 v = detail::relative_log(detail::relative(mean, set.rotations[i]));
    s += w * v * v.transpose();
    sum_w += w;
  }
  Dispersion out;
  if (!(sum_w > 0)) return out;
  Confidence axes;  // the ellipsoid of S at radius 1: semi-axes are the standard deviations
  detail::fill_ellipsoid(s / sum_w, 1.0, axes);
  out.std_dev = axes.semi_axes;
  out.axes = axes.directions;
  return out;
}

SetDispersion set_dispersion(const RotationSet& set, const std::vector<MethodResult>& results) {
  const MethodResult* about = find_result(results, "ri-rv");
  if (!about || about->status == Status::failed) {
    about = nullptr;
    for (const MethodResult& r : results)
      if (r.status != Status::failed && !r.axis_only && !about) about = &r;
  }
  if (!about) return {};
  return {about->id, dispersion(set, about->rotation)};
}

}  // namespace rotavg
