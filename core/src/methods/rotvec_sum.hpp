// The rotation-vector sum behind rva (Eq. 19): the hottest loop of the
// non-iterative methods, kept in one vectorised kernel.
#pragma once

#include <cstddef>

#include "rotavg/core/rotation.hpp"

namespace rotavg::detail {

// Sum over [begin, end) of weight_i * log(q_i), the principal log of each
// unit quaternion (q and -q give the same vector). `weights` may be null
// (all ones).
Vec3 weighted_rotvec_sum(const Quat* q, const double* weights, std::size_t begin, std::size_t end);

}  // namespace rotavg::detail
