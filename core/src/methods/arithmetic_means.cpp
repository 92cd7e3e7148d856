// Non-bi-invariant arithmetic means: normalised quaternion mean (Eq. 7) and
// rotation-vector mean (Eq. 19).
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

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

namespace {

// The samples beyond 90 degrees (|w| < cos 45 deg): only they can lie near
// the 180-degree shell of the rotation-vector ball.
constexpr double kFarW = 0.70710678118654752;

struct FarScatter {
  Mat3 m = Mat3::Zero();  // sum w v v^T of the far samples' vector parts
  FarScatter& operator+=(const FarScatter& o) {
    m += o.m;
    return *this;
  }
};

struct FarSides {
  double along = 0, against = 0;  // weight of far samples with v.a > 0, < 0
  long long against_count = 0;
  FarSides& operator+=(const FarSides& o) {
    along += o.along, against += o.against, against_count += o.against_count;
    return *this;
  }
};

// A rotation near 180 deg about a has rotation vectors near +pi a and -pi a:
// samples on both sides of the shell are near each other in SO(3) but far
// apart in the ball, and their arithmetic mean (Eq. 19) is near none of them
// (Rz(179 deg) and Rz(-179 deg) average to the identity). The far samples'
// vector parts (canonical q, w >= 0) then point both ways along their
// principal axis a.
FarSides shell_sides(const RotationSet& set) {
  const FarScatter scatter =
      parallel_block_sum(set.size(), FarScatter{}, [&](std::size_t b, std::size_t e) {
        FarScatter s;
        for (std::size_t i = b; i < e; ++i) {
          const Quat& q = set.rotations[i];
          if (!(std::abs(q.w()) < kFarW) || !(set.weight(i) > 0)) continue;
          s.m.noalias() += set.weight(i) * q.vec() * q.vec().transpose();
        }
        return s;
      });
  if (!(scatter.m.trace() > 0)) return {};
  const Vec3 a = Eigen::SelfAdjointEigenSolver<Mat3>(scatter.m).eigenvectors().col(2);
  return parallel_block_sum(set.size(), FarSides{}, [&](std::size_t b, std::size_t e) {
    FarSides s;
    for (std::size_t i = b; i < e; ++i) {
      const double w = set.weight(i);
      if (!(std::abs(set.rotations[i].w()) < kFarW) || !(w > 0)) continue;
      const double side = canonical(set.rotations[i]).vec().dot(a);
      if (side > 0) s.along += w;
      if (side < 0) s.against += w, ++s.against_count;
    }
    return s;
  });
}

}  // namespace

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
  } else if (const FarSides sides = shell_sides(set); sides.against > 0 && sides.along > 0) {
    const double share =
        100.0 * std::min(sides.against, sides.along) / (sides.against + sides.along);
    std::ostringstream msg;
    msg.precision(3);
    msg << "the samples beyond 90 degrees lie on both sides of the 180-degree shell of the "
        << "rotation-vector ball (" << share << "% of their weight on the smaller side): "
        << "rotation vectors near +pi a and -pi a are near each other as rotations, but their "
        << "arithmetic mean is near neither; use ri-rv or eu-svd";
    out.warnings.push_back(msg.str());
  }
  return out;
}

}  // namespace rotavg::detail
