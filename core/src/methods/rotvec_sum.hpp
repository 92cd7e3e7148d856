// The rotation-vector sum behind rva (Eq. 19): the hottest loop of the
// non-iterative methods, kept in one vectorised kernel.
#pragma once

#include <cstddef>

#include "rotavg/core/rotation.hpp"

namespace rotavg::detail {

// A rotation by pi has two rotation vectors, +pi axis and -pi axis. The sum
// takes the one of the canonical quaternion (w = 0: first non-zero of x, y, z
// positive) and counts the samples this close to pi (|w| below kNearPiW),
// whose choice the mean depends on.
constexpr double kNearPiW = 1e-12;

struct RotvecSum {
  Vec3 sum = Vec3::Zero();
  double near_pi = 0;  // count of samples of non-zero weight with |w| < kNearPiW
  RotvecSum& operator+=(const RotvecSum& o) {
    sum += o.sum, near_pi += o.near_pi;
    return *this;
  }
};

// Sum over [begin, end) of weight_i * log(q_i), the principal log of each
// unit quaternion (q and -q give the same vector). `weights` may be null
// (all ones).
RotvecSum weighted_rotvec_sum(const Quat* q, const double* weights, std::size_t begin,
                              std::size_t end);

}  // namespace rotavg::detail
