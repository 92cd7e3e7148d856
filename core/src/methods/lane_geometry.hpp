// The vectorised Newton kernels of the iterative methods (rotvec_stats.cpp for
// ri-rv, log_stats.cpp for ri-m, l1_stats.cpp for ri-l1) share this: the
// sample seen from the estimate, the Hessian and distance sums, the lane loop
// and its AVX2 and baseline builds. Everything is written as selects instead
// of branches so the lanes of a loop vectorise. Their files are built without
// trapping maths (GCC keeps a ?: whose arm may trap as a branch); denominators
// are 1 where a select drops the quotient.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

#include "methods/fast_math.hpp"
#include "methods/kernel_choice.hpp"
#include "methods/riemannian_common.hpp"

namespace rotavg::detail {

// Samples per step, summed in independent lanes (one AVX2 register).
constexpr std::size_t kLanes = 4;

// The canonical relative quaternion q* q_i (w >= 0), as relative() gives it.
struct LaneRelative {
  double x, y, z, w;
  double norm;       // |vec| = sin(angle / 2)
  double angle;      // geodesic angle, [0, pi]
  bool cut;          // on the cut locus (w < kCutLocusW)
  bool small;        // |vec| < 1e-4: the series forms below
  double norm_or_1;  // |vec|, or 1 where small
};

// `q`: the estimate's x, y, z, w; `b`: the sample's, as Eigen stores them.
__attribute__((always_inline)) inline LaneRelative lane_relative(const double* q, const double* b) {
  const double qx = q[0], qy = q[1], qz = q[2], qw = q[3];
  const double bx = b[0], by = b[1], bz = b[2], bw = b[3];
  LaneRelative r;
  r.w = qw * bw + (qx * bx + qy * by + qz * bz);
  r.x = qw * bx - bw * qx - (qy * bz - qz * by);
  r.y = qw * by - bw * qy - (qz * bx - qx * bz);
  r.z = qw * bz - bw * qz - (qx * by - qy * bx);
  const double sign = r.w < 0 ? -1.0 : 1.0;
  r.w *= sign, r.x *= sign, r.y *= sign, r.z *= sign;
  r.norm = std::sqrt(r.x * r.x + r.y * r.y + r.z * r.z);
  r.angle = 2.0 * atan2_nonneg(r.norm, r.w);
  r.cut = r.w < kCutLocusW;
  r.small = r.norm < 1e-4;
  r.norm_or_1 = r.small ? 1.0 : r.norm;
  return r;
}

// Per-lane sums of a Hessian in body coordinates of the form k v v^T + c I
// (each sample's), v the relative quaternion's vector part.
struct HessianLanes {
  double xx[kLanes] = {}, xy[kLanes] = {}, xz[kLanes] = {};
  double yy[kLanes] = {}, yz[kLanes] = {}, zz[kLanes] = {}, c[kLanes] = {};

  // wk v v^T + wc I into lane j, v the relative quaternion's vector part.
  __attribute__((always_inline)) void add(std::size_t j, double wk, double wc,
                                          const LaneRelative& r) {
    xx[j] += wk * r.x * r.x, xy[j] += wk * r.x * r.y, xz[j] += wk * r.x * r.z;
    yy[j] += wk * r.y * r.y, yz[j] += wk * r.y * r.z, zz[j] += wk * r.z * r.z;
    c[j] += wc;
  }
  // The Hessian of (1/2) d^2 of a sample of weight `wt` into lane j
  // (half_squared_distance_hessian); on the cut locus (`as_cut`) its
  // one-sided term u u^T, u = vec / |vec|, instead.
  __attribute__((always_inline)) void add_half_squared(std::size_t j, double wt,
                                                       const LaneRelative& r, bool as_cut) {
    const double half = 0.5 * r.angle;
    const double c_far = half * r.w / r.norm_or_1;
    const double k = as_cut    ? 1.0 / r.norm_or_1 / r.norm_or_1
                     : r.small ? 1.0 / 3.0 + 2.0 * half * half / 15.0
                               : (1.0 - c_far) / (r.norm_or_1 * r.norm_or_1);
    const double ck = as_cut ? 0.0 : r.small ? 1.0 - half * half / 3.0 : c_far;
    add(j, wt * k, wt * ck, r);
  }
  // The lanes' total, added in lane order.
  Mat3 total() const {
    Mat3 out = Mat3::Zero();
    double sum_c = 0;
    for (std::size_t j = 0; j < kLanes; ++j) {
      Mat3 h;
      h << xx[j], xy[j], xz[j], xy[j], yy[j], yz[j], xz[j], yz[j], zz[j];
      out += h;
      sum_c += c[j];
    }
    out.diagonal().array() += sum_c;
    return out;
  }
};

// The sums every kernel keeps of the distances: its cost, the largest angle
// and the count on the cut locus (both over samples of non-zero weight: a
// sample of weight 0 is not there).
struct DistanceLanes {
  double cost[kLanes] = {}, max_angle[kLanes] = {}, at_pi[kLanes] = {};

  // A sample of weight `wt` whose term of the cost is `term`.
  __attribute__((always_inline)) void add(std::size_t j, double wt, const LaneRelative& r,
                                          double term) {
    const double live = wt != 0 ? 1.0 : 0.0;  // a product, not a select: this one vectorises
    const double angle = live * r.angle;
    max_angle[j] = max_angle[j] < angle ? angle : max_angle[j];
    cost[j] += term;
    at_pi[j] += r.cut ? live : 0.0;
  }
  // The lanes' totals, added in lane order.
  double total_cost() const { return sum(cost); }
  long long total_at_pi() const { return static_cast<long long>(sum(at_pi)); }
  double largest_angle() const {
    double out = 0;
    for (double a : max_angle) out = std::max(out, a);
    return out;
  }

 private:
  static double sum(const double (&lanes)[kLanes]) {
    double out = 0;
    for (double v : lanes) out += v;
    return out;
  }
};

// Every kernel's totals of its `distance` and `hessian` lanes into `out`.
template <class Lanes, class Out>
void add_common_totals(const Lanes& a, Out& out) {
  out.hessian = a.hessian.total();
  out.cost = a.distance.total_cost();
  out.max_angle = a.distance.largest_angle();
  out.at_pi = a.distance.total_at_pi();
}

// The estimate's quaternion as the kernels read it: x, y, z, w.
using EstimateQuat = std::array<double, 4>;
inline EstimateQuat estimate_quat(const Quat& q) { return {q.x(), q.y(), q.z(), q.w()}; }

// A kernel is its Lanes (per-lane partial sums), an always-inline
// add_sample(Lanes&, lane, sample's x y z w, weight, const Estimate&) and
// Out totals(const Lanes&), both found beside Lanes. Its lanes over samples
// [begin, end) of `q`: kLanes samples at a time into lanes 0..kLanes-1, which
// the compiler vectorises, then the tail into lane 0 (`weights` read only
// when kWeighted).
template <class Lanes, bool kWeighted, class Estimate>
__attribute__((always_inline)) inline Lanes lanes_of(const Quat* q, const double* weights,
                                                     std::size_t begin, std::size_t end,
                                                     const Estimate& e) {
  static_assert(sizeof(Quat) == 4 * sizeof(double), "Quat must be four packed doubles");
  Lanes a;
  if (begin >= end) return a;
  const double* c = q[0].coeffs().data();
  std::size_t i = begin;
  for (; i + kLanes <= end; i += kLanes) {
    for (std::size_t j = 0; j < kLanes; ++j) {
      add_sample(a, j, c + 4 * (i + j), kWeighted ? weights[i + j] : 1.0, e);
    }
  }
  for (; i < end; ++i) add_sample(a, std::size_t{0}, c + 4 * i, kWeighted ? weights[i] : 1.0, e);
  return a;
}

// The builds of a kernel: the loop is inlined into each, compiled for its target.
template <class Lanes, bool kWeighted, class Estimate>
auto kernel_baseline(const Quat* q, const double* w, std::size_t b, std::size_t e,
                     const Estimate& x) {
  return totals(lanes_of<Lanes, kWeighted>(q, w, b, e, x));
}

#if ROTAVG_HAVE_AVX2_KERNELS
template <class Lanes, bool kWeighted, class Estimate>
ROTAVG_TARGET_AVX2 auto kernel_avx2(const Quat* q, const double* w, std::size_t b, std::size_t e,
                                    const Estimate& x) {
  return totals(lanes_of<Lanes, kWeighted>(q, w, b, e, x));
}
#endif

// The kernel of `Lanes` over samples [begin, end) of `q` (`weights` may be
// null: all ones) at the estimate `x`, in the build active_kernels() picks.
template <class Lanes, class Estimate>
auto run_kernel(const Quat* q, const double* weights, std::size_t begin, std::size_t end,
                const Estimate& x) {
#if ROTAVG_HAVE_AVX2_KERNELS
  if (active_kernels() == Kernels::avx2)
    return weights ? kernel_avx2<Lanes, true>(q, weights, begin, end, x)
                   : kernel_avx2<Lanes, false>(q, weights, begin, end, x);
#endif
  return weights ? kernel_baseline<Lanes, true>(q, weights, begin, end, x)
                 : kernel_baseline<Lanes, false>(q, weights, begin, end, x);
}

}  // namespace rotavg::detail
