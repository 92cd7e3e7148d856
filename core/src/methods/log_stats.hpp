// The per-sample sums behind ri-m's Newton step (Eq. 10-11), in one
// branch-free, vectorised kernel (lane_geometry.hpp), as rotvec_stats.hpp is for ri-rv.
#pragma once

#include <algorithm>
#include <cstddef>

#include "rotavg/core/rotation.hpp"

namespace rotavg::detail {

struct LogStats {
  Vec3 log_sum = Vec3::Zero();  // sum w_i log(R^T R_i), body frame: -(Eq. 11 residual)
  Mat3 hessian = Mat3::Zero();  // sum w_i Hess (1/2) d_i^2
  double cost = 0;              // sum w_i d_i^2, Eq. 10
  double max_angle = 0;         // over samples of non-zero weight
  long long at_pi = 0;          // samples of non-zero weight on the cut locus, left out of the sums
  long long at_pi_index = -1;   // the first of them
  LogStats& operator+=(const LogStats& o) {
    log_sum += o.log_sum, hessian += o.hessian, cost += o.cost;
    max_angle = std::max(max_angle, o.max_angle);
    if (at_pi_index < 0) at_pi_index = o.at_pi_index;
    at_pi += o.at_pi;
    return *this;
  }
};

// The sums over samples [begin, end) of `q` (weights may be null: all ones)
// at the estimate `estimate`.
LogStats log_stats(const Quat* q, const double* weights, std::size_t begin, std::size_t end,
                   const Quat& estimate);

}  // namespace rotavg::detail
