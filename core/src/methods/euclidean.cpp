// Euclidean means: projection of the arithmetic mean of rotation matrices on
// SO(3), by SVD (Eq. 4) and by polar decomposition (Eq. 3).
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <sstream>

#include "methods/method_impl.hpp"
#include "methods/parallel_sum.hpp"

namespace rotavg::detail {

double total_weight(const RotationSet& set) {
  if (!set.weighted()) return static_cast<double>(set.size());
  const double* w = set.weights.data();
  // Blocked like every other sum: a plain loop over 10^5 equal weights is off
  // by 1e-11 relative, which moved rva's mean by 3e-12 rad.
  return parallel_sum(set.size(), 0.0, [w](std::size_t i, double& acc) { acc += w[i]; });
}

Mat3 arithmetic_mean_matrix(const QuatMoments& m) {
  Mat3 r;
  // Entries of R(q) (Eigen's toRotationMatrix convention) summed over samples.
  r(0, 0) = m.ww + m.xx - m.yy - m.zz;
  r(1, 1) = m.ww - m.xx + m.yy - m.zz;
  r(2, 2) = m.ww - m.xx - m.yy + m.zz;
  r(0, 1) = 2 * (m.xy - m.wz);
  r(1, 0) = 2 * (m.xy + m.wz);
  r(0, 2) = 2 * (m.xz + m.wy);
  r(2, 0) = 2 * (m.xz - m.wy);
  r(1, 2) = 2 * (m.yz - m.wx);
  r(2, 1) = 2 * (m.yz + m.wx);
  return r / m.sum_w;
}

RawResult eu_svd(const QuatMoments& moments) {
  const Mat3 mean = arithmetic_mean_matrix(moments);
  Eigen::JacobiSVD<Mat3> svd(mean, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Mat3& u = svd.matrixU();
  const Mat3& v = svd.matrixV();
  const double d = (u * v.transpose()).determinant() < 0 ? -1.0 : 1.0;
  const Eigen::Vector3d s = svd.singularValues();
  RawResult out;
  // tr(R^T M) is maximised uniquely iff s2 + d*s3 > 0 (Eq. 2 has one solution).
  if (!(s(1) + d * s(2) > 1e-12 * std::max(1.0, s(0)))) {
    std::ostringstream msg;
    msg << "the arithmetic mean of the rotation matrices has singular values " << s(0) << ", "
        << s(1) << ", " << s(2) << ": its projection on SO(3) is not unique";
    out.message = msg.str();
    return out;
  }
  const Mat3 r = u * Eigen::Vector3d(1.0, 1.0, d).asDiagonal() * v.transpose();  // Eq. 4
  out.rotation = quat_from_matrix(r);
  out.status = Status::ok;
  return out;
}

RawResult eu_pd(const QuatMoments& moments) {
  const Mat3 mean = arithmetic_mean_matrix(moments);
  RawResult out;
  const double det = mean.determinant();
  if (!(det > 0)) {
    std::ostringstream msg;
    msg << "det of the arithmetic mean of the rotation matrices is " << det
        << " <= 0: its polar factor is not a proper rotation (use eu-svd)";
    out.message = msg.str();
    return out;
  }
  Eigen::SelfAdjointEigenSolver<Mat3> eig(mean.transpose() * mean);
  const Eigen::Vector3d lambda = eig.eigenvalues();
  if (!(lambda(0) > 1e-24 * std::max(1.0, lambda(2)))) {
    out.message = "the arithmetic mean of the rotation matrices is singular";
    return out;
  }
  // Eq. 3: R = M S^-1 with S = (M^T M)^(1/2).
  const Mat3 s_inv = eig.eigenvectors() * lambda.cwiseSqrt().cwiseInverse().asDiagonal() *
                     eig.eigenvectors().transpose();
  out.rotation = quat_from_matrix(mean * s_inv);
  out.status = Status::ok;
  return out;
}

}  // namespace rotavg::detail
