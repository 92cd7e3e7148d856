#include "methods/rotvec_stats.hpp"

#include <cmath>

#include "methods/lane_geometry.hpp"
#include "rotavg/core/angles.hpp"

namespace rotavg::detail {
namespace {

// Per-lane partial sums.
struct Lanes {
  double ex[kLanes] = {}, ey[kLanes] = {}, ez[kLanes] = {};  // eq18
  double cx[kLanes] = {}, cy[kLanes] = {}, cz[kLanes] = {};  // cut_sum
  DistanceLanes distance;
  HessianLanes hessian;
};

// The estimate's terms, unpacked for the lanes.
struct RvEstimate {
  EstimateQuat q;     // its quaternion
  double fx, fy, fz;  // Eq. 16's axis f
  double a1, a3, a4, sin_t, sinc_t;
};

// One sample `b` (x, y, z, w as Eigen stores it) of weight `wt` into lane j.
__attribute__((always_inline)) inline void add_sample(Lanes& a, std::size_t j, const double* b,
                                                      double wt, const RvEstimate& e) {
  const LaneRelative r = lane_relative(e.q.data(), b);
  a.distance.add(j, wt, r, wt * r.angle * r.angle);  // Eq. 14
  // Eq. 18's factor dphi_i / sin dphi_i, sin dphi_i = 2 |vec| w.
  const double over_sin =
      r.small ? 1.0 + r.angle * r.angle / 6.0 : r.angle / (r.cut ? 1.0 : 2.0 * r.norm_or_1 * r.w);
  // Eq. 16 from the sample's canonical quaternion.
  const double bw = b[3];
  const double ss = bw < 0 ? -1.0 : 1.0;
  const double w = ss * bw, vx = ss * b[0], vy = ss * b[1], vz = ss * b[2];
  const double vf = vx * e.fx + vy * e.fy + vz * e.fz;
  const double gv = 2.0 * e.a1 * vf + 4.0 * e.sinc_t * w;
  const double gf = 2.0 * e.a3 * vf * vf - 2.0 * w * w * e.sin_t + 4.0 * w * vf * e.a4;
  const double f18 = r.cut ? 0.0 : wt * over_sin;
  a.ex[j] += f18 * (gv * vx + gf * e.fx);
  a.ey[j] += f18 * (gv * vy + gf * e.fy);
  a.ez[j] += f18 * (gv * vz + gf * e.fz);
  a.hessian.add_half_squared(j, wt, r, r.cut);
  // On the cut locus (dphi_i = pi) f is not differentiable and g_i / sin
  // dphi_i is 0/0, so the sample is left out of Eq. 18. Every direction lowers
  // dphi_i: it pulls one-sided, pi u along its relative axis u, so a point on
  // a ridge moves off it.
  const double pull = r.cut ? wt * kPi / r.norm_or_1 : 0.0;
  a.cx[j] += pull * r.x, a.cy[j] += pull * r.y, a.cz[j] += pull * r.z;
}

// The sums from the lanes, added in lane order.
RvStats totals(const Lanes& a) {
  RvStats out;
  for (std::size_t j = 0; j < kLanes; ++j) {
    out.eq18 += Vec3(a.ex[j], a.ey[j], a.ez[j]);
    out.cut_sum += Vec3(a.cx[j], a.cy[j], a.cz[j]);
  }
  add_common_totals(a, out);
  return out;
}

}  // namespace

RvStats rotvec_stats(const Quat* q, const double* weights, std::size_t begin, std::size_t end,
                     const Quat& estimate, const EstimateTerms& t) {
  const RvEstimate e{estimate_quat(estimate),
                     t.axis.x(),
                     t.axis.y(),
                     t.axis.z(),
                     t.a1,
                     t.a3,
                     t.a4,
                     t.sin_t,
                     t.sinc_t};
  return run_kernel<Lanes>(q, weights, begin, end, e);
}

}  // namespace rotavg::detail
