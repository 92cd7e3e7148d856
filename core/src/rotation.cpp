// Conversions between rotation representations, exact near 0 and pi.
#include "rotavg/core/rotation.hpp"

#include <cmath>
#include <stdexcept>

#include "rotavg/core/angles.hpp"

namespace rotavg {

double sinc(double x) {
  // Series below 1e-4: the next term (x^6/5040) is below double precision.
  if (std::abs(x) < 1e-4) {
    const double x2 = x * x;
    return 1.0 - x2 / 6.0 + x2 * x2 / 120.0;
  }
  return std::sin(x) / x;
}

Quat canonical(const Quat& q) {
  const double c[4] = {q.w(), q.x(), q.y(), q.z()};
  for (double v : c) {
    if (v > 0) return q;
    if (v < 0) return Quat(-q.w(), -q.x(), -q.y(), -q.z());
  }
  return q;  // zero quaternion: left to callers to reject
}

Mat3 matrix_from_quat(const Quat& q) { return q.normalized().toRotationMatrix(); }

Quat quat_from_matrix(const Mat3& m) {
  // Eigen uses the largest of trace and diagonal (Shepperd), stable at pi.
  return canonical(Quat(m).normalized());
}

Quat quat_from_rotvec(const Vec3& v) {
  const double half = 0.5 * v.norm();
  const Vec3 xyz = v * (0.5 * sinc(half));  // sin(theta/2)/theta, exact at 0
  return Quat(std::cos(half), xyz.x(), xyz.y(), xyz.z());
}

Mat3 matrix_from_rotvec(const Vec3& v) { return quat_from_rotvec(v).toRotationMatrix(); }

Vec3 rotvec_from_quat(const Quat& qin) {
  const Quat q = canonical(qin.normalized());
  const Vec3 xyz = q.vec();
  const double s = xyz.norm();
  const double w = q.w();
  // theta / sin(theta/2) with theta = 2 atan2(s, w); w >= 0 here.
  double factor;
  if (s < 1e-8 * w) {
    factor = 2.0 / w * (1.0 - s * s / (3.0 * w * w));
  } else {
    factor = 2.0 * std::atan2(s, w) / s;
  }
  return xyz * factor;
}

Vec3 rotvec_from_matrix(const Mat3& m) { return rotvec_from_quat(quat_from_matrix(m)); }

AxisAngle axis_angle_from_quat(const Quat& qin) {
  const Quat q = canonical(qin.normalized());
  // stableNorm: norm() underflows to 0 for tiny angles and would lose the axis.
  const double s = q.vec().stableNorm();
  AxisAngle out;
  out.angle = 2.0 * std::atan2(s, q.w());
  if (s > 0) out.axis = q.vec() / s;
  return out;
}

Quat quat_from_axis_angle(const Vec3& axis, double angle) {
  const double n = axis.norm();
  if (!(n > 0) || !std::isfinite(n)) {
    if (angle == 0) return Quat::Identity();
    throw std::invalid_argument("rotation axis has zero or non-finite length");
  }
  return quat_from_rotvec(axis / n * angle);
}

double twist_angle(const Quat& q, const Vec3& axis) {
  // Projecting q's vector part on the axis gives the twist quaternion
  // (w, (v.a) a) up to its norm; its angle is 2 atan2(v.a, w).
  const double s = q.vec().dot(axis);
  const double w = q.w();
  if (s == 0.0 && w == 0.0) return 0.0;
  double angle = 2.0 * std::atan2(s, w);  // in (-2pi, 2pi]
  if (angle > kPi) angle -= 2.0 * kPi;
  if (angle <= -kPi) angle += 2.0 * kPi;
  return angle;
}

double rotation_angle(const Quat& q) { return 2.0 * std::atan2(q.vec().norm(), std::abs(q.w())); }

double geodesic_distance(const Quat& a, const Quat& b) {
  return rotation_angle(a.conjugate() * b);  // Eq. 13
}

}  // namespace rotavg
