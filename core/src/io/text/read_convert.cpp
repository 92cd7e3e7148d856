#include "io/text/read_convert.hpp"

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>

#include "io/text/read_text.hpp"
#include "rotavg/core/euler.hpp"

namespace rotavg::io::detail {
namespace {

Verdict from_quat(const double* c, Quat& out, std::string& message, bool want_text) {
  const Quat q(c[0], c[1], c[2], c[3]);
  const double s = q.squaredNorm();
  // Unit to the rounding of printed digits (|q| - 1 about (s - 1) / 2): one
  // Newton step for 1/sqrt(s) normalises to 1e-24, without sqrt or division.
  const double off = std::abs(s - 1.0);
  if (off <= 1e-15) {  // unit to the last bits: keep the values, so files round-trip
    out = q;
    return Verdict::ok;
  }
  if (off <= 2.0 * kRoundingTolerance) {
    out = Quat(q.coeffs() * (1.5 - 0.5 * s));
    return Verdict::ok;
  }
  const double n = std::sqrt(s);
  if (n == 0.0) {
    message = "zero quaternion: not a rotation";
    return Verdict::error;
  }
  if (!(std::abs(n - 1.0) <= kUnitTolerance)) {  // also catches an overflowed norm
    message = "quaternion norm " + number_text(n) + " is not 1 (tolerance 1e-6): not a rotation";
    return Verdict::error;
  }
  out = Quat(q.coeffs() / n);
  if (want_text) message = "quaternion norm " + number_text(n) + " is not 1; normalised";
  return Verdict::warning;
}

// Nearest rotation in the Frobenius norm: U diag(1, 1, det(U V^T)) V^T.
Mat3 project_to_rotation(const Mat3& m) {
  const Eigen::JacobiSVD<Mat3> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 d = Mat3::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  return svd.matrixU() * d * svd.matrixV().transpose();
}

Verdict from_matrix(const Layout& layout, const double* c, Quat& out, std::string& message,
                    bool want_text) {
  Mat3 m;
  m << c[0], c[1], c[2], c[3], c[4], c[5], c[6], c[7], c[8];  // row-major in the file
  const double det = m.determinant();
  const double off = (m.transpose() * m - Mat3::Identity()).cwiseAbs().maxCoeff();
  if (!(det > 0.0)) {
    message = "matrix has det " + number_text(det) +
              (det < 0.0 ? ": improper (a reflection), not a rotation" : ": not a rotation");
    return Verdict::error;
  }
  if (off <= kRoundingTolerance) {
    out = quat_from_matrix(m).normalized();
    return Verdict::ok;
  }
  const std::string deviation = "max |R^T R - I| = " + number_text(off);
  if (off <= kUnitTolerance) {  // orthonormal to the tolerance: project without a fuss
    out = quat_from_matrix(project_to_rotation(m)).normalized();
    return Verdict::ok;
  }
  if (!layout.orthonormalize || !std::isfinite(off)) {
    message = "matrix is not orthonormal (" + deviation +
              ", tolerance 1e-6); --orthonormalize projects it onto the nearest rotation";
    return Verdict::error;
  }
  out = quat_from_matrix(project_to_rotation(m)).normalized();
  if (want_text)
    message = "matrix is not orthonormal (" + deviation + "); projected onto the nearest rotation";
  return Verdict::warning;
}

Verdict from_axis_angle(const Layout& layout, const double* c, Quat& out, std::string& message) {
  Vec3 axis(c[0], c[1], c[2]);
  const double angle = c[3] * layout.angle_scale;
  const double scale = axis.cwiseAbs().maxCoeff();  // avoids overflow in the norm
  if (scale == 0.0) {
    if (angle != 0.0) {
      message = "zero axis with a non-zero angle: not a rotation";
      return Verdict::error;
    }
    out = Quat::Identity();
    return Verdict::ok;
  }
  axis /= scale;
  out = quat_from_axis_angle(axis / axis.norm(), angle);
  return Verdict::ok;
}

// An angle too large to mean a rotation (`value` as in the file, before --degrees).
bool absurd_angle(const Layout& layout, double value, const char* what, std::string& message) {
  if (std::abs(value * layout.angle_scale) <= kMaxAngle) return false;
  message = std::string(what) + " " + number_text(value) +
            (layout.angle_scale == 1.0 ? " rad" : " deg") +
            " is too large to be a rotation angle (limit 1e6 rad, about 159155 turns)";
  return true;
}

}  // namespace

Verdict convert_row(const Layout& layout, const double* c, Quat& out, std::string& message,
                    bool want_warning_text, int& component) {
  component = -1;
  switch (layout.format.kind) {
    case RotationKind::euler:
      for (int k = 0; k < 3; ++k) {
        if (absurd_angle(layout, c[k], "angle", message)) {
          component = k;
          return Verdict::error;
        }
      }
      break;
    case RotationKind::axis_angle:
      if (absurd_angle(layout, c[3], "angle", message)) {
        component = 3;
        return Verdict::error;
      }
      break;
    case RotationKind::rotvec: {
      // The angle is the vector's length (scaled first: the norm of 1e200 overflows).
      const double scale = std::max({std::abs(c[0]), std::abs(c[1]), std::abs(c[2])});
      const double angle =
          scale == 0.0 ? 0.0 : scale * Vec3(c[0] / scale, c[1] / scale, c[2] / scale).norm();
      if (absurd_angle(layout, angle, "rotation vector of length", message)) {
        return Verdict::error;
      }
      break;
    }
    default:
      break;
  }
  Verdict v = Verdict::ok;
  switch (layout.format.kind) {
    case RotationKind::quat:
      v = from_quat(c, out, message, want_warning_text);
      break;
    case RotationKind::matrix:
      v = from_matrix(layout, c, out, message, want_warning_text);
      break;
    case RotationKind::rotvec:
      out = quat_from_rotvec(Vec3(c[0], c[1], c[2]) * layout.angle_scale);
      break;
    case RotationKind::axis_angle:
      v = from_axis_angle(layout, c, out, message);
      break;
    case RotationKind::euler:
      out = quat_from_euler(Vec3(c[0], c[1], c[2]) * layout.angle_scale, layout.format.euler);
      break;
  }
  // Quaternions and matrices were checked above; the other formats go through
  // trigonometry that huge values could break.
  const bool checked =
      layout.format.kind == RotationKind::quat || layout.format.kind == RotationKind::matrix;
  if (v != Verdict::error && !checked &&
      !(out.coeffs().allFinite() && std::abs(out.norm() - 1.0) < 1e-9)) {
    message = "the values do not give a finite unit rotation";  // e.g. angles too large to use
    return Verdict::error;
  }
  return v;
}

}  // namespace rotavg::io::detail
