// One frame's least-squares rigid rotation by Horn's quaternion method (Horn
// 1987, J. Opt. Soc. Am. A 4:629): the unit quaternion is the eigenvector of
// the largest eigenvalue of the symmetric 4x4 matrix N built from the
// cross-covariance S; a quaternion is always a proper rotation (det = +1).
// The eigenvalue by Newton on N's characteristic polynomial and the vector
// from its adjugate (Theobald 2005, Acta Cryst. A 61:478), Eigen's solver as
// the fallback.
#include <Eigen/Eigenvalues>
#include <cmath>

#include "rotavg/core/markers.hpp"

namespace rotavg {
namespace {

using Mat4 = Eigen::Matrix4d;
using Vec4 = Eigen::Vector4d;

double minor3(const Mat4& a, int skip_row, int skip_col) {
  int r[3], c[3];
  for (int i = 0, k = 0; i < 4; ++i)
    if (i != skip_row) r[k++] = i;
  for (int j = 0, k = 0; j < 4; ++j)
    if (j != skip_col) c[k++] = j;
  const auto m = [&](int i, int j) { return a(r[i], c[j]); };
  return m(0, 0) * (m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1)) -
         m(0, 1) * (m(1, 0) * m(2, 2) - m(1, 2) * m(2, 0)) +
         m(0, 2) * (m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0));
}

// The eigenvector of N's largest eigenvalue lambda, unit length. Column j of
// adj(N - lambda I) is v v_j times a constant, so the column of the largest
// diagonal cofactor (v_j^2) is the best conditioned: 7 minors, not 16.
Vec4 top_eigenvector(const Mat4& n, double lambda) {
  const Mat4 a = n - lambda * Mat4::Identity();
  int col = 0;
  double diagonal = -1.0;
  for (int j = 0; j < 4; ++j) {
    const double d = std::abs(minor3(a, j, j));
    if (d > diagonal) {
      diagonal = d;
      col = j;
    }
  }
  Vec4 v;
  for (int i = 0; i < 4; ++i) v[i] = ((i + col) % 2 ? -1.0 : 1.0) * minor3(a, col, i);
  const double scale2 = std::max(lambda * lambda, 1e-300);
  if (v.squaredNorm() > 1e-16 * scale2 * scale2 * scale2) return v.normalized();
  // A (nearly) repeated eigenvalue: the adjugate vanishes; ask Eigen.
  const Eigen::SelfAdjointEigenSolver<Mat4> solver(n);
  return solver.eigenvectors().col(3);
}

}  // namespace

bool fit_frame(const Vec3* reference, const Vec3* measured, const std::uint8_t* seen, std::size_t n,
               Quat& rotation, double& rms) {
  std::size_t count = 0;
  Vec3 pbar = Vec3::Zero(), ybar = Vec3::Zero();
  for (std::size_t k = 0; k < n; ++k) {
    if (!seen[k]) continue;
    ++count;
    pbar += reference[k];
    ybar += measured[k];
  }
  if (count < 3) return false;
  pbar /= static_cast<double>(count);
  ybar /= static_cast<double>(count);
  // Plain scalar sums: Eigen's outer-product updates of stack matrices stall
  // on store forwarding here.
  double sxx = 0, sxy = 0, sxz = 0, syx = 0, syy = 0, syz = 0, szx = 0, szy = 0, szz = 0;
  double cxx = 0, cxy = 0, cxz = 0, cyy = 0, cyz = 0, czz = 0;
  double gp = 0.0, gy = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    if (!seen[k]) continue;
    const double px = reference[k].x() - pbar.x(), py = reference[k].y() - pbar.y(),
                 pz = reference[k].z() - pbar.z();
    const double yx = measured[k].x() - ybar.x(), yy = measured[k].y() - ybar.y(),
                 yz = measured[k].z() - ybar.z();
    sxx += px * yx, sxy += px * yy, sxz += px * yz;  // S_ab = sum p_a y_b
    syx += py * yx, syy += py * yy, syz += py * yz;
    szx += pz * yx, szy += pz * yy, szz += pz * yz;
    cxx += px * px, cxy += px * py, cxz += px * pz, cyy += py * py, cyz += py * pz, czz += pz * pz;
    gp += px * px + py * py + pz * pz;
    gy += yx * yx + yy * yy + yz * yz;
  }
  Mat3 s, scatter;
  s << sxx, sxy, sxz, syx, syy, syz, szx, szy, szz;
  scatter << cxx, cxy, cxz, cxy, cyy, cyz, cxz, cyz, czz;
  // Collinear reference points leave the turn about their line open: the
  // scatter's second eigenvalue (its 2x2 principal minors) must not vanish.
  const double m2 = scatter(0, 0) * scatter(1, 1) - scatter(0, 1) * scatter(1, 0) +
                    scatter(0, 0) * scatter(2, 2) - scatter(0, 2) * scatter(2, 0) +
                    scatter(1, 1) * scatter(2, 2) - scatter(1, 2) * scatter(2, 1);
  const double tr = scatter.trace();
  if (!(m2 > 1e-6 * tr * tr)) return false;

  Mat4 nm;  // Horn 1987, Section 4
  nm << s(0, 0) + s(1, 1) + s(2, 2), s(1, 2) - s(2, 1), s(2, 0) - s(0, 2), s(0, 1) - s(1, 0),
      s(1, 2) - s(2, 1), s(0, 0) - s(1, 1) - s(2, 2), s(0, 1) + s(1, 0), s(2, 0) + s(0, 2),
      s(2, 0) - s(0, 2), s(0, 1) + s(1, 0), -s(0, 0) + s(1, 1) - s(2, 2), s(1, 2) + s(2, 1),
      s(0, 1) - s(1, 0), s(2, 0) + s(0, 2), s(1, 2) + s(2, 1), -s(0, 0) - s(1, 1) + s(2, 2);
  // det(N - lambda I) = lambda^4 + c2 lambda^2 + c1 lambda + c0
  const double c2 = -2.0 * s.squaredNorm();
  const double c1 = -8.0 * s.determinant();
  const double c0 = nm.determinant();
  double lambda = 0.5 * (gp + gy);  // an upper bound of the largest eigenvalue
  for (int it = 0; it < 60; ++it) {
    const double l2 = lambda * lambda;
    const double f = (l2 + c2) * l2 + c1 * lambda + c0;
    const double df = 4.0 * l2 * lambda + 2.0 * c2 * lambda + c1;
    if (df == 0.0) break;
    const double step = f / df;
    lambda -= step;
    if (std::abs(step) <= 1e-13 * std::abs(lambda)) break;
  }
  const Vec4 q = top_eigenvector(nm, lambda);
  rotation = Quat(q[0], q[1], q[2], q[3]);
  if (rotation.w() < 0.0) rotation.coeffs() = -rotation.coeffs();
  // The residual summed directly (sum |p|^2 + sum |y|^2 - 2 lambda_max would
  // cancel to noise for exact fits).
  const Mat3 r = rotation.toRotationMatrix();
  double sum = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    if (seen[k]) sum += (r * (reference[k] - pbar) - (measured[k] - ybar)).squaredNorm();
  }
  rms = std::sqrt(sum / static_cast<double>(count));
  // Coordinates so large that N's minors overflow give no unit quaternion:
  // such a frame cannot be fitted, and is dropped as the collinear ones are.
  return std::isfinite(rms) && rotation.coeffs().allFinite() &&
         std::abs(rotation.squaredNorm() - 1.0) < 1e-12;
}

}  // namespace rotavg
