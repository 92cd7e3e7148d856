#include "methods/log_stats.hpp"

#include <array>

#include "methods/lane_geometry.hpp"

namespace rotavg::detail {
namespace {

// Per-lane partial sums.
struct Lanes {
  double lx[kLanes] = {}, ly[kLanes] = {}, lz[kLanes] = {};  // log_sum
  DistanceLanes distance;
  HessianLanes hessian;
};

using EstimateQuat = std::array<double, 4>;

// One sample `b` (x, y, z, w as Eigen stores it) of weight `wt` into lane j.
__attribute__((always_inline)) inline void add_sample(Lanes& a, std::size_t j, const double* b,
                                                      double wt, const EstimateQuat& e) {
  const LaneRelative r = lane_relative(e.data(), b);
  // The principal log of a rotation by pi is not unique: such a sample is
  // counted (ri-m then fails) and left out of the sums.
  a.distance.add(j, wt, r);
  const double in_sums = r.cut ? 0.0 : wt;
  // Principal log angle * vec / |vec| (relative_log), 2 vec / w near angle 0.
  const bool tiny = r.norm < 1e-8;
  const double factor = tiny ? 2.0 / r.w : r.angle / (tiny ? 1.0 : r.norm);
  const double wf = in_sums * factor;
  a.lx[j] += wf * r.x, a.ly[j] += wf * r.y, a.lz[j] += wf * r.z;
  a.hessian.add(j, in_sums, r, false);
}

// The kernel for run_kernel (lane_geometry.hpp).
struct Kernel {
  using Out = LogStats;
  using Estimate = EstimateQuat;  // x, y, z, w
  template <bool kWeighted>
  __attribute__((always_inline)) static Out sums(const Quat* q, const double* weights,
                                                 std::size_t begin, std::size_t end,
                                                 const Estimate& e) {
    Lanes a;
    for_each_lane<kWeighted>(
        q, weights, begin,
        end, [&](std::size_t j, const double* b, double wt) __attribute__((always_inline)) {
          add_sample(a, j, b, wt, e);
        });
    LogStats out;
    for (std::size_t j = 0; j < kLanes; ++j) out.log_sum += Vec3(a.lx[j], a.ly[j], a.lz[j]);
    out.hessian = a.hessian.total();
    out.cost = a.distance.total_cost();
    out.max_angle = a.distance.largest_angle();
    out.at_pi = a.distance.total_at_pi();
    // Rare (ri-m stops at the first): find the first such sample again.
    for (std::size_t k = begin; out.at_pi > 0 && k < end; ++k) {
      if ((!kWeighted || weights[k] != 0) && lane_relative(e.data(), q[k].coeffs().data()).cut) {
        out.at_pi_index = static_cast<long long>(k);
        break;
      }
    }
    return out;
  }
};

}  // namespace

LogStats log_stats(const Quat* q, const double* weights, std::size_t begin, std::size_t end,
                   const Quat& estimate) {
  const EstimateQuat e = {estimate.x(), estimate.y(), estimate.z(), estimate.w()};
  return run_kernel<Kernel>(q, weights, begin, end, e);
}

}  // namespace rotavg::detail
