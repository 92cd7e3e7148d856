// From a covariance of the tangent error to the region's semi-axes and
// directions, its axis cone and its angle interval.
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "confidence/confidence_impl.hpp"
#include "methods/riemannian_common.hpp"
#include "rotavg/core/angles.hpp"

namespace rotavg::detail {

Mat3 left_jacobian_inverse(const Vec3& v) {
  const double t = v.norm();
  Mat3 k;
  k << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  // Jl^-1 = I - [v]/2 + (1/t^2 - (1 + cos t) / (2 t sin t)) [v]^2 (Barfoot 2017, Eq. 7.75).
  const double c = t < 1e-4 ? 1.0 / 12.0 + t * t / 720.0
                            : 1.0 / (t * t) - (1 + std::cos(t)) / (2 * t * std::sin(t));
  return Mat3::Identity() - 0.5 * k + c * k * k;
}

void fill_ellipsoid(const Mat3& covariance, double radius2, Confidence& region) {
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(0.5 * (covariance + covariance.transpose()));
  for (int k = 0; k < 3; ++k) {
    const int from = 2 - k;  // ascending eigenvalues: largest first
    region.semi_axes(k) = std::sqrt(std::max(0.0, radius2 * eig.eigenvalues()(from)));
    Vec3 d = eig.eigenvectors().col(from);
    int big = 0;  // a fixed sign: the largest component positive
    d.cwiseAbs().maxCoeff(&big);
    region.directions.col(k) = d(big) < 0 ? Vec3(-d) : d;
  }
}

void fill_axis_and_angle(const Mat3& covariance, const Quat& estimate, Confidence& region) {
  const double level = region.level;
  const Vec3 phi = rotvec_from_quat(estimate);
  const double angle = phi.norm();
  // phi(estimate * exp(e)) = phi + Jr(phi)^-1 e to first order (Barfoot 2017, Eq. 7.76).
  const Mat3 to_rotvec = right_jacobian(phi).inverse();
  const Mat3 cov_phi = to_rotvec * covariance * to_rotvec.transpose();
  const Vec3 axis = angle > 0 ? Vec3(phi / angle) : Vec3::UnitX();
  // Angle: d|phi| = axis . dphi; a normal interval at the level.
  const double sd_angle = std::sqrt(std::max(0.0, axis.dot(cov_phi * axis)));
  const double n = region.effective_n;
  const double z = std::sqrt(hotelling_quantile(level, 1, n));  // Student t, n - 1 dof
  region.angle_low = std::max(0.0, angle - z * sd_angle);
  region.angle_high = std::min(kPi, angle + z * sd_angle);
  // Axis: d axis = (I - a a^T) dphi / |phi|; the region holds the identity -> any axis.
  const Eigen::LDLT<Mat3> ldlt(cov_phi);
  const double to_identity = phi.dot(ldlt.solve(phi));
  if (!(angle > 0) || !(to_identity > hotelling_quantile(level, 3, n))) {
    region.axis_cone = kPi;
    return;
  }
  const Mat3 across = Mat3::Identity() - axis * axis.transpose();
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(across * cov_phi * across);
  const double spread =
      std::sqrt(std::max(0.0, hotelling_quantile(level, 2, n) * eig.eigenvalues()(2)));
  region.axis_cone = std::atan2(spread, angle);
}

}  // namespace rotavg::detail
