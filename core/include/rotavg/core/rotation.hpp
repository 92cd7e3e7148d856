// Rotation types and exact conversions between matrix, unit quaternion,
// rotation vector and axis-angle. All functions are accurate near angle 0 and
// near and at angle pi (no NaN, no lost axis).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace rotavg {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;  // Eigen stores x, y, z, w; accessors w(), x()...

struct AxisAngle {
  Vec3 axis{1.0, 0.0, 0.0};  // unit; (1,0,0) by convention when angle == 0
  double angle = 0.0;        // radians, in [0, pi]
};

// Quaternion with w >= 0; ties (w == 0) broken so the first non-zero of
// x, y, z is positive. q and -q map to the same canonical quaternion.
Quat canonical(const Quat& q);

Mat3 matrix_from_quat(const Quat& q);
// Shepperd's method: picks the largest diagonal combination, exact near pi.
Quat quat_from_matrix(const Mat3& m);

// exp: rotation vector (axis * angle, any length) to rotation.
Quat quat_from_rotvec(const Vec3& v);
Mat3 matrix_from_rotvec(const Vec3& v);
// log: principal rotation vector, |v| in [0, pi].
Vec3 rotvec_from_quat(const Quat& q);
Vec3 rotvec_from_matrix(const Mat3& m);

AxisAngle axis_angle_from_quat(const Quat& q);
Quat quat_from_axis_angle(const Vec3& axis, double angle);  // axis need not be unit

// Rotation angle in [0, pi], computed with atan2 (accurate at 0 and pi).
double rotation_angle(const Quat& q);
// Geodesic (Riemannian) distance: angle of a^-1 b, Eq. 12-13.
double geodesic_distance(const Quat& a, const Quat& b);

// Signed angle of the twist of q about the unit `axis` in the swing-twist
// decomposition q = swing * twist (twist about `axis`, swing about an axis
// perpendicular to it), in (-pi, pi]; the same for q and -q. For a rotation
// about `axis` it is the signed rotation angle (the pendulum angle of the
// paper's test case 4). 0 when q turns `axis` by exactly pi (no twist defined).
double twist_angle(const Quat& q, const Vec3& axis);

// sin(x)/x and friends, evaluated by series near 0 so they are exact there.
double sinc(double x);

}  // namespace rotavg
