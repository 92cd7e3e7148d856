// The per-sample sums behind ri-rv's Newton step (Eq. 14-18): the hottest
// loop of the global check, kept in one branch-free, vectorised kernel so
// far samples (outliers) cost a pass no more than near ones.
#pragma once

#include <algorithm>
#include <cstddef>

#include "rotavg/core/riemannian_gradient.hpp"
#include "rotavg/core/rotation.hpp"

namespace rotavg::detail {

struct RvStats {
  Vec3 eq18 = Vec3::Zero();     // sum w_i (dphi_i / sin dphi_i) g_i = -grad f, Eq. 18
  Mat3 hessian = Mat3::Zero();  // sum w_i Hess (1/2) d_i^2, body frame
  Vec3 cut_sum = Vec3::Zero();  // sum w_i pi u_i over samples at relative angle pi
  double cost = 0;              // f = sum w_i dphi_i^2, Eq. 14
  double max_angle = 0;         // over samples of non-zero weight
  long long at_pi = 0;          // samples of non-zero weight on the cut locus
  RvStats& operator+=(const RvStats& o) {
    eq18 += o.eq18, hessian += o.hessian, cut_sum += o.cut_sum, cost += o.cost;
    at_pi += o.at_pi;
    max_angle = std::max(max_angle, o.max_angle);
    return *this;
  }
};

// The sums over samples [begin, end) of `q` (weights may be null: all ones)
// at the estimate `estimate` = exp(phi), whose Eq. 16 terms are `e`.
RvStats rotvec_stats(const Quat* q, const double* weights, std::size_t begin, std::size_t end,
                     const Quat& estimate, const EstimateTerms& e);

}  // namespace rotavg::detail
