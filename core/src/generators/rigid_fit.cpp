// Least-squares rigid rotation between two point sets (Kabsch 1976; Horn 1987).
#include <Eigen/SVD>
#include <stdexcept>

#include "rotavg/core/generators.hpp"

namespace rotavg {

Quat fit_rigid_rotation(const std::vector<Vec3>& reference, const std::vector<Vec3>& measured) {
  if (reference.size() != measured.size() || reference.size() < 3)
    throw std::invalid_argument("rigid fit needs two sets of at least 3 matching points");
  Vec3 pbar = Vec3::Zero(), ybar = Vec3::Zero();
  for (std::size_t k = 0; k < reference.size(); ++k) {
    pbar += reference[k];
    ybar += measured[k];
  }
  pbar /= static_cast<double>(reference.size());
  ybar /= static_cast<double>(reference.size());
  Mat3 h = Mat3::Zero();  // cross-covariance sum (p - pbar)(y - ybar)^T
  for (std::size_t k = 0; k < reference.size(); ++k)
    h += (reference[k] - pbar) * (measured[k] - ybar).transpose();
  const Eigen::JacobiSVD<Mat3> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Mat3 u = svd.matrixU(), v = svd.matrixV();
  // Flip the weakest direction if needed so the result is proper (det = +1).
  Mat3 d = Mat3::Identity();
  d(2, 2) = (v * u.transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  return quat_from_matrix(v * d * u.transpose());
}

}  // namespace rotavg
