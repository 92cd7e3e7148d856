// The quaternion second moment, one pass: lanes of independent accumulators
// so that the loop vectorises (as rotvec_sum.cpp does), in blocks summed in a
// fixed order (parallel_sum.hpp).
#include "methods/moments.hpp"

#include "methods/kernel_choice.hpp"
#include "methods/parallel_sum.hpp"

namespace rotavg::detail {
namespace {

constexpr std::size_t kLanes = 4;
constexpr int kTerms = 12;  // ww wx wy wz xx xy xz yy yz zz, sum w, sum w^2

template <bool kWeighted>
__attribute__((always_inline)) inline QuatMoments moments_of(const Quat* q, const double* weights,
                                                             std::size_t begin, std::size_t end) {
  static_assert(sizeof(Quat) == 4 * sizeof(double), "Quat must be four packed doubles");
  const double* c = q[0].coeffs().data();  // x, y, z, w per sample
  double a[kTerms][kLanes] = {};
  const auto add = [&](std::size_t i, std::size_t j) {
    const double* r = c + 4 * i;
    const double x = r[0], y = r[1], z = r[2], w = r[3];
    const double k = kWeighted ? weights[i] : 1.0;
    const double kw = k * w, kx = k * x, ky = k * y;
    a[0][j] += kw * w, a[1][j] += kw * x, a[2][j] += kw * y, a[3][j] += kw * z;
    a[4][j] += kx * x, a[5][j] += kx * y, a[6][j] += kx * z;
    a[7][j] += ky * y, a[8][j] += ky * z, a[9][j] += k * z * z;
    a[10][j] += k, a[11][j] += k * k;
  };
  std::size_t i = begin;
  for (; i + kLanes <= end; i += kLanes) {
    for (std::size_t j = 0; j < kLanes; ++j) add(i + j, j);
  }
  for (std::size_t j = 0; i < end; ++i, ++j) add(i, j);
  double t[kTerms];
  for (int k = 0; k < kTerms; ++k) t[k] = (a[k][0] + a[k][1]) + (a[k][2] + a[k][3]);
  QuatMoments m;
  m.ww = t[0], m.wx = t[1], m.wy = t[2], m.wz = t[3], m.xx = t[4], m.xy = t[5], m.xz = t[6];
  m.yy = t[7], m.yz = t[8], m.zz = t[9], m.sum_w = t[10], m.sum_w2 = t[11];
  return m;
}

QuatMoments moments_block_baseline(const Quat* q, const double* w, std::size_t b, std::size_t e) {
  return w ? moments_of<true>(q, w, b, e) : moments_of<false>(q, w, b, e);
}

#if ROTAVG_HAVE_AVX2_KERNELS
ROTAVG_TARGET_AVX2 QuatMoments moments_block_avx2(const Quat* q, const double* w, std::size_t b,
                                                  std::size_t e) {
  return w ? moments_of<true>(q, w, b, e) : moments_of<false>(q, w, b, e);
}
#endif

QuatMoments moments_block(const Quat* q, const double* w, std::size_t b, std::size_t e) {
#if ROTAVG_HAVE_AVX2_KERNELS
  if (active_kernels() == Kernels::avx2) return moments_block_avx2(q, w, b, e);
#endif
  return moments_block_baseline(q, w, b, e);
}

}  // namespace

Eigen::Matrix4d QuatMoments::scatter() const {
  Eigen::Matrix4d k;
  k << ww, wx, wy, wz, wx, xx, xy, xz, wy, xy, yy, yz, wz, xz, yz, zz;
  return k / sum_w;
}

QuatMoments quaternion_moments(const RotationSet& set) {
  const Quat* q = set.rotations.data();
  const double* w = set.weighted() ? set.weights.data() : nullptr;
  return parallel_block_sum(set.size(), QuatMoments{}, [&](std::size_t b, std::size_t e) {
    return moments_block(q, w, b, e);
  });
}

}  // namespace rotavg::detail
