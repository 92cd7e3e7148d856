// The per-sample sums behind ri-l1's Weiszfeld and Newton steps, in one
// branch-free, vectorised kernel (lane_geometry.hpp), as rotvec_stats.hpp is for ri-rv.
#pragma once

#include <algorithm>
#include <cstddef>

#include "rotavg/core/rotation.hpp"

namespace rotavg::detail {

// Below this angle a sample coincides with the estimate: its distance is not
// differentiable there and it enters through the subgradient condition.
constexpr double kCoincident = 1e-12;

struct L1Stats {
  Vec3 unit_sum = Vec3::Zero();  // sum w_i u_i over non-coincident samples: -grad
  Mat3 hessian = Mat3::Zero();   // sum w_i Hess d_i = sum w_i (c_i / t_i)(I - u_i u_i^T), off pi
  double inverse_sum = 0;        // sum w_i / t_i: Weiszfeld's step scale
  double cost = 0;               // sum w_i t_i
  double coincident_weight = 0;
  double max_angle = 0;  // over samples of non-zero weight
  long long at_pi = 0;   // samples of non-zero weight on the cut locus
  L1Stats& operator+=(const L1Stats& o) {
    unit_sum += o.unit_sum, hessian += o.hessian, inverse_sum += o.inverse_sum;
    cost += o.cost, coincident_weight += o.coincident_weight, at_pi += o.at_pi;
    max_angle = std::max(max_angle, o.max_angle);
    return *this;
  }
};

// The sums over samples [begin, end) of `q` (weights may be null: all ones)
// at the estimate `estimate`.
L1Stats l1_stats(const Quat* q, const double* weights, std::size_t begin, std::size_t end,
                 const Quat& estimate);

}  // namespace rotavg::detail
