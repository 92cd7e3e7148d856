#include "methods/log_stats.hpp"

#include "methods/lane_geometry.hpp"

namespace rotavg::detail {
namespace {

// Per-lane partial sums.
struct Lanes {
  double lx[kLanes] = {}, ly[kLanes] = {}, lz[kLanes] = {};  // log_sum
  DistanceLanes distance;
  HessianLanes hessian;
};

// One sample `b` (x, y, z, w as Eigen stores it) of weight `wt` into lane j.
__attribute__((always_inline)) inline void add_sample(Lanes& a, std::size_t j, const double* b,
                                                      double wt, const EstimateQuat& e) {
  const LaneRelative r = lane_relative(e.data(), b);
  // The principal log of a rotation by pi is not unique: such a sample is
  // counted (ri-m then fails) and left out of the sums.
  a.distance.add(j, wt, r, wt * r.angle * r.angle);  // Eq. 10
  const double in_sums = r.cut ? 0.0 : wt;
  // Principal log angle * vec / |vec| (relative_log), 2 vec / w near angle 0.
  const bool tiny = r.norm < 1e-8;
  const double factor = tiny ? 2.0 / r.w : r.angle / (tiny ? 1.0 : r.norm);
  const double wf = in_sums * factor;
  a.lx[j] += wf * r.x, a.ly[j] += wf * r.y, a.lz[j] += wf * r.z;
  a.hessian.add_half_squared(j, in_sums, r, false);
}

// The sums from the lanes, added in lane order.
LogStats totals(const Lanes& a) {
  LogStats out;
  for (std::size_t j = 0; j < kLanes; ++j) out.log_sum += Vec3(a.lx[j], a.ly[j], a.lz[j]);
  add_common_totals(a, out);
  return out;
}

}  // namespace

LogStats log_stats(const Quat* q, const double* weights, std::size_t begin, std::size_t end,
                   const Quat& estimate) {
  const EstimateQuat e = estimate_quat(estimate);
  LogStats out = run_kernel<Lanes>(q, weights, begin, end, e);
  // Rare (ri-m stops at the first): find the first such sample again.
  for (std::size_t k = begin; out.at_pi > 0 && k < end; ++k) {
    if ((!weights || weights[k] != 0) && lane_relative(e.data(), q[k].coeffs().data()).cut) {
      out.at_pi_index = static_cast<long long>(k);
      break;
    }
  }
  return out;
}

}  // namespace rotavg::detail
