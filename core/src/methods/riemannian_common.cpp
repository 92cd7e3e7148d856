#include "methods/riemannian_common.hpp"

#include <cmath>

#include "rotavg/core/angles.hpp"

namespace rotavg::detail {

Mat3 half_squared_distance_hessian(const Relative& r) {
  const double a = r.norm;
  const double half = 0.5 * r.angle;
  double c;  // (t/2) cot(t/2)
  double k;  // (1 - c) / a^2, finite as a -> 0
  if (a < 1e-4) {
    c = 1.0 - half * half / 3.0;
    k = 1.0 / 3.0 + 2.0 * half * half / 15.0;
  } else {
    c = half * r.w / a;
    k = (1.0 - c) / (a * a);
  }
  return k * r.vec * r.vec.transpose() + c * Mat3::Identity();
}

Mat3 right_jacobian(const Vec3& phi) {
  const double t = phi.norm();
  Mat3 k;
  k << 0, -phi.z(), phi.y(), phi.z(), 0, -phi.x(), -phi.y(), phi.x(), 0;
  const double s = sinc(0.5 * t);
  const double a = 0.5 * s * s;  // (1 - cos t) / t^2
  const double b = t < 1e-3 ? 1.0 / 6.0 - t * t / 120.0 : (t - std::sin(t)) / (t * t * t);
  return Mat3::Identity() - a * k + b * k * k;
}

Vec3 wrap_rotvec(const Vec3& phi) {
  const double t = phi.norm();
  if (t <= kPi) return phi;
  return rotvec_from_quat(quat_from_rotvec(phi));
}

}  // namespace rotavg::detail
