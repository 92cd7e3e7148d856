// Non-bi-invariant arithmetic means: normalised quaternion mean (Eq. 7) and
// rotation-vector mean (Eq. 19).
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <sstream>

#include "methods/method_impl.hpp"
#include "methods/parallel_sum.hpp"
#include "methods/rotvec_sum.hpp"

namespace rotavg::detail {
namespace {

// Principal eigenvector of sum w_i q_i q_i^T over at most `limit` evenly
// strided samples: a sign-free reference for the hemisphere alignment.
Quat hemisphere_reference(const RotationSet& set, std::size_t limit) {
  const std::size_t stride = std::max<std::size_t>(1, set.size() / limit);
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  for (std::size_t i = 0; i < set.size(); i += stride) {
    const Eigen::Vector4d v = set.rotations[i].coeffs();
    m.noalias() += set.weight(i) * v * v.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(m);
  const Eigen::Vector4d top = eig.eigenvectors().col(3);
  return canonical(Quat(top(3), top(0), top(1), top(2)));
}

struct Sum4 {
  Eigen::Vector4d v = Eigen::Vector4d::Zero();
  long long ties = 0;
  Sum4& operator+=(const Sum4& o) {
    v += o.v;
    ties += o.ties;
    return *this;
  }
};

// Whether every sample of non-zero weight is the same rotation (up to rounding):
// then the mean is that rotation, whatever representation averages it.
bool all_same_rotation(const RotationSet& set) {
  const Quat* first = nullptr;
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (set.weight(i) == 0) continue;
    if (!first) first = &set.rotations[i];
    if ((first->conjugate() * set.rotations[i]).vec().norm() > 1e-12) return false;
  }
  return true;
}

}  // namespace

RawResult qaa(const RotationSet& set) {
  const Eigen::Vector4d ref = hemisphere_reference(set, 8192).coeffs();
  const Quat* q = set.rotations.data();
  // A sample (almost) orthogonal to the reference has no preferred sign; it
  // keeps its canonical sign so that q and -q still give the same answer.
  constexpr double kTie = 1e-12;
  const Sum4 sum = parallel_sum(set.size(), Sum4{}, [&](std::size_t i, Sum4& acc) {
    const Eigen::Vector4d c = canonical(q[i]).coeffs();
    const double dot = c.dot(ref);
    const bool tie = std::abs(dot) < kTie;
    acc.ties += tie;
    acc.v += (set.weight(i) * ((dot < 0 && !tie) ? -1.0 : 1.0)) * c;  // Eq. 7 numerator
  });
  RawResult out;
  const double norm = sum.v.norm();
  if (!(norm > 1e-12 * total_weight(set))) {
    out.message = "the hemisphere-aligned quaternions sum to zero: the mean is undefined";
    return out;
  }
  const Eigen::Vector4d mean = sum.v / norm;  // Eq. 7
  out.rotation = canonical(Quat(mean(3), mean(0), mean(1), mean(2)));
  out.status = Status::ok;
  if (sum.ties > 0) {
    std::ostringstream msg;
    msg << sum.ties << " sample(s) lie 180 degrees from the reference rotation: their quaternion "
        << "sign, and so this mean, is ambiguous";
    out.warnings.push_back(msg.str());
  }
  return out;
}

RawResult rva(const RotationSet& set) {
  const double* weights = set.weights.empty() ? nullptr : set.weights.data();
  const RotvecSum sum =
      parallel_block_sum(set.size(), RotvecSum{}, [&](std::size_t b, std::size_t e) {
        return weighted_rotvec_sum(set.rotations.data(), weights, b, e);  // Eq. 19 numerator
      });
  RawResult out;
  out.rotation = quat_from_rotvec(sum.sum / total_weight(set));  // Eq. 19
  out.status = Status::ok;
  if (sum.near_pi > 0 && !all_same_rotation(set)) {
    std::ostringstream msg;
    msg << sum.near_pi << " sample(s) are rotations by 180 degrees, whose rotation vector is "
        << "+pi or -pi times the axis: the mean takes the sign of the canonical quaternion and "
        << "depends on that choice, so it is ambiguous";
    out.warnings.push_back(msg.str());
  }
  return out;
}

}  // namespace rotavg::detail
