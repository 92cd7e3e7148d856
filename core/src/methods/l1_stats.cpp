#include "methods/l1_stats.hpp"

#include "methods/lane_geometry.hpp"

namespace rotavg::detail {
namespace {

// Per-lane partial sums.
struct Lanes {
  double ux[kLanes] = {}, uy[kLanes] = {}, uz[kLanes] = {};  // unit_sum
  double inverse[kLanes] = {}, coincident[kLanes] = {};
  DistanceLanes distance;
  HessianLanes hessian;
};

// One sample `b` (x, y, z, w as Eigen stores it) of weight `wt` into lane j.
__attribute__((always_inline)) inline void add_sample(Lanes& a, std::size_t j, const double* b,
                                                      double wt, const EstimateQuat& e) {
  const LaneRelative r = lane_relative(e.data(), b);
  a.distance.add(j, wt, r, wt * r.angle);
  // A coincident sample enters the subgradient test only; one at pi pulls
  // one-sided (any direction lowers d_i) and adds no curvature.
  const bool coincident = r.angle < kCoincident;
  a.coincident[j] += coincident ? wt : 0.0;
  const double apart = coincident ? 0.0 : wt;
  const double inv_norm = 1.0 / (coincident ? 1.0 : r.norm);  // u = vec / |vec|
  const double wu = apart * inv_norm;
  a.ux[j] += wu * r.x, a.uy[j] += wu * r.y, a.uz[j] += wu * r.z;
  a.inverse[j] += apart / (coincident ? 1.0 : r.angle);
  // Hess d_i = (c_i / t_i)(I - u u^T), c_i / t_i = w / (2 |vec|) with c_i = (t/2) cot(t/2).
  const double wc = r.cut ? 0.0 : apart * r.w * 0.5 * inv_norm;
  a.hessian.add(j, -wc * inv_norm * inv_norm, wc, r);
}

// The sums from the lanes, added in lane order.
L1Stats totals(const Lanes& a) {
  L1Stats out;
  for (std::size_t j = 0; j < kLanes; ++j) {
    out.unit_sum += Vec3(a.ux[j], a.uy[j], a.uz[j]);
    out.inverse_sum += a.inverse[j];
    out.coincident_weight += a.coincident[j];
  }
  add_common_totals(a, out);
  return out;
}

}  // namespace

L1Stats l1_stats(const Quat* q, const double* weights, std::size_t begin, std::size_t end,
                 const Quat& estimate) {
  return run_kernel<Lanes>(q, weights, begin, end, estimate_quat(estimate));
}

}  // namespace rotavg::detail
