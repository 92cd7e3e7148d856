#include "methods/rotvec_sum.hpp"

#include <cmath>

#include "methods/fast_math.hpp"
#include "methods/kernel_choice.hpp"

namespace rotavg::detail {
namespace {

// Samples per step: the factor loop then runs as independent vector lanes
// (two AVX2 registers, four SSE2), hiding the latency of the polynomial.
constexpr std::size_t kLanes = 8;

// The factor with the canonical sign folded in: log(-q) = log(q). At w = 0
// (either sign of zero) the sign of the first non-zero of x, y, z decides, as
// in canonical(), so a rotation by pi gives the same vector for q and -q.
inline double signed_factor(double x, double y, double z, double w) {
  const double sign = w != 0 ? w : (x != 0 ? x : (y != 0 ? y : z));
  return std::copysign(log_factor(std::abs(w), x * x + y * y + z * z), sign);
}

// The loop proper; inlined into each clone so it is compiled for its target.
template <bool kWeighted>
__attribute__((always_inline)) inline RotvecSum rotvec_sum(const Quat* q, const double* weights,
                                                           std::size_t begin, std::size_t end) {
  // Eigen stores each quaternion as x, y, z, w; plain strided loads let the
  // compiler vectorise across the lanes.
  static_assert(sizeof(Quat) == 4 * sizeof(double), "Quat must be four packed doubles");
  if (begin >= end) return {};
  const double* c = q[0].coeffs().data();
  double sx[kLanes] = {}, sy[kLanes] = {}, sz[kLanes] = {}, pi[kLanes] = {};
  std::size_t i = begin;
  for (; i + kLanes <= end; i += kLanes) {
    for (std::size_t j = 0; j < kLanes; ++j) {
      const double* r = c + 4 * (i + j);
      const double f = signed_factor(r[0], r[1], r[2], r[3]);
      const double wf = kWeighted ? weights[i + j] * f : f;
      sx[j] += wf * r[0];
      sy[j] += wf * r[1];
      sz[j] += wf * r[2];
      pi[j] += std::abs(r[3]) < kNearPiW && (!kWeighted || weights[i + j] > 0) ? 1.0 : 0.0;
    }
  }
  RotvecSum out;
  for (std::size_t j = 0; j < kLanes; ++j) {
    out.sum += Vec3(sx[j], sy[j], sz[j]);
    out.near_pi += pi[j];
  }
  for (; i < end; ++i) {
    const double* r = c + 4 * i;
    const double f = (kWeighted ? weights[i] : 1.0) * signed_factor(r[0], r[1], r[2], r[3]);
    out.sum += f * Vec3(r[0], r[1], r[2]);
    out.near_pi += std::abs(r[3]) < kNearPiW && (!kWeighted || weights[i] > 0) ? 1.0 : 0.0;
  }
  return out;
}

template <bool kWeighted>
RotvecSum rotvec_sum_baseline(const Quat* q, const double* w, std::size_t b, std::size_t e) {
  return rotvec_sum<kWeighted>(q, w, b, e);
}

#if ROTAVG_HAVE_AVX2_KERNELS
// 4-wide division and loads make this build about twice as fast (bench_methods).
template <bool kWeighted>
ROTAVG_TARGET_AVX2 RotvecSum rotvec_sum_avx2(const Quat* q, const double* w, std::size_t b,
                                             std::size_t e) {
  return rotvec_sum<kWeighted>(q, w, b, e);
}
#endif

}  // namespace

RotvecSum weighted_rotvec_sum(const Quat* q, const double* weights, std::size_t begin,
                              std::size_t end) {
#if ROTAVG_HAVE_AVX2_KERNELS
  if (active_kernels() == Kernels::avx2)
    return weights ? rotvec_sum_avx2<true>(q, weights, begin, end)
                   : rotvec_sum_avx2<false>(q, weights, begin, end);
#endif
  return weights ? rotvec_sum_baseline<true>(q, weights, begin, end)
                 : rotvec_sum_baseline<false>(q, weights, begin, end);
}

}  // namespace rotavg::detail
