// hinge-axis: the direct fixed-axis fit of the pendulum (test case 4, Section
// 4.5): the unit a minimising sum w_i |(R_i - I) a|^2, the axis that every
// sample moves least.
#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <string>

#include "methods/method_impl.hpp"
#include "rotavg/core/angles.hpp"
#include "rotavg/core/text.hpp"

namespace rotavg::detail {
namespace {

// Below this every sample is the identity to rounding (angles under ~1e-12 rad).
constexpr double kNoRotation = 1e-24;
// Relative gap of the two smallest eigenvalues under which the axis is not unique.
constexpr double kNotUnique = 1e-9;
// The best axis moved at least a third as far (rms) as the next-best direction (ratio of
// mean squares 0.1; the simulated pendulum has 4e-4, test case 2 0.17).
constexpr double kWeakRatio = 0.1;

// The angle between a and R a from the mean of |(R - I) a|^2 = mu: chord 2 sin(psi / 2).
double moved_deg(double mu) {
  return to_degrees(2.0 * std::asin(std::min(1.0, 0.5 * std::sqrt(std::max(0.0, mu)))));
}

// The sign of the axis: the weighted mean twist about it is >= 0 (a pendulum's
// angles are then positive about it); a mean twist of 0 keeps the first
// non-zero component positive, as canonical() does for quaternions.
Vec3 oriented(const RotationSet& set, const Vec3& a) {
  double sum = 0;
  for (std::size_t i = 0; i < set.size(); ++i)
    sum += set.weight(i) * twist_angle(set.rotations[i], a);
  if (sum < 0) return -a;
  if (sum > 0) return a;
  for (int k = 0; k < 3; ++k)
    if (a[k] != 0) return a[k] < 0 ? Vec3(-a) : a;
  return a;
}

}  // namespace

// |(R - I) a|^2 = a^T (2I - R - R^T) a, and 2I - R - R^T = 4 (|v|^2 I - v v^T)
// for q = (w, v): the sum is 4 (tr V I - V) with V = sum w_i v_i v_i^T, so the
// least eigenvector of sum w_i (2I - R_i - R_i^T) is the top eigenvector of V
// (no cancellation near the identity, and the same for q and -q).
RawResult hinge_axis(const RotationSet& set, const SolverOptions&, SharedWork& work) {
  const Eigen::Matrix4d k = work.moments().scatter();  // sum w q q^T / sum w
  const Mat3 v = k.bottomRightCorner<3, 3>();
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(v);
  RawResult out;
  if (eig.info() != Eigen::Success || !eig.eigenvalues().allFinite()) {
    out.message = "the eigen-decomposition failed";
    return out;
  }
  const double trace = v.trace();
  // mu_1 <= mu_2 <= mu_3: the mean of |(R_i - I) a|^2 along the eigenvectors.
  const double mu1 = 4.0 * (trace - eig.eigenvalues()[2]);
  const double mu2 = 4.0 * (trace - eig.eigenvalues()[1]);
  const double mu3 = 4.0 * (trace - eig.eigenvalues()[0]);
  if (!(mu3 > kNoRotation)) {
    out.message =
        "the samples do not rotate (every angle below 1e-12 rad): every axis is equally fixed";
    return out;
  }
  if (!(mu2 - mu1 > kNotUnique * mu3)) {
    out.message =
        "not unique: the samples move a whole plane of axes equally little (the two "
        "smallest eigenvalues of sum w_i (2I - R_i - R_i^T) are equal)";
    return out;
  }
  out.status = Status::ok;
  out.axis = oriented(set, eig.eigenvectors().col(2).normalized());
  if (set.size() == 1)
    out.warnings.push_back("one sample: the axis is that rotation's own axis, not a fit");
  if (mu1 > kWeakRatio * mu2)
    out.warnings.push_back("the samples do not turn about one fixed axis: the best axis moves " +
                           significant(moved_deg(mu1), 3) + "°" + " rms, the next-best direction " +
                           significant(moved_deg(mu2), 3) + "°");
  return out;
}

}  // namespace rotavg::detail
