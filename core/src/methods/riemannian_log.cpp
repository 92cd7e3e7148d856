// ri-m: the Riemannian mean as the root of sum_i log(R_i^T R) = 0 (Eq. 10-11),
// solved by Newton's method in the tangent space with the principal log.
#include <Eigen/Cholesky>
#include <sstream>

#include "methods/parallel_sum.hpp"
#include "methods/riemannian_common.hpp"

namespace rotavg::detail {
namespace {

struct LogStats {
  Vec3 log_sum = Vec3::Zero();  // sum w_i log(R^T R_i), body frame: -(Eq. 11 residual)
  Mat3 hessian = Mat3::Zero();  // sum w_i Hess (1/2) d_i^2
  double cost = 0;              // sum w_i d_i^2, Eq. 10
  double max_angle = 0;
  long long at_pi = 0;
  long long at_pi_index = -1;
  LogStats& operator+=(const LogStats& o) {
    log_sum += o.log_sum, hessian += o.hessian, cost += o.cost;
    max_angle = std::max(max_angle, o.max_angle);
    if (at_pi_index < 0) at_pi_index = o.at_pi_index;
    at_pi += o.at_pi;
    return *this;
  }
};

LogStats log_stats(const RotationSet& set, const Quat& q) {
  const Quat* qs = set.rotations.data();
  return parallel_sum(set.size(), LogStats{}, [&](std::size_t i, LogStats& s) {
    const double w = set.weight(i);
    if (w == 0) return;
    const Relative r = relative(q, qs[i]);
    s.max_angle = std::max(s.max_angle, r.angle);
    s.cost += w * r.angle * r.angle;
    if (r.w < kCutLocusW) {  // principal log of a rotation by pi is not unique
      if (s.at_pi_index < 0) s.at_pi_index = static_cast<long long>(i);
      ++s.at_pi;
      return;
    }
    s.log_sum += w * relative_log(r);
    s.hessian += w * half_squared_distance_hessian(r);
  });
}

LocalSolution newton_log(const RotationSet& set, const Quat& start, const SolverOptions& opt) {
  const double total = total_weight(set);
  LocalSolution out;
  Quat q = start;
  LogStats s = log_stats(set, q);
  for (int it = 0;; ++it) {
    out.iterations = it;
    if (cancelled(opt)) return cancelled_solution(it);
    if (s.at_pi > 0) {
      std::ostringstream msg;
      msg << "principal logarithm of R_i^T R does not exist: sample " << s.at_pi_index + 1
          << " is at relative angle pi from the estimate at iteration " << it;
      out.status = Status::failed;
      out.message = msg.str();
      return out;
    }
    const Vec3 g = s.log_sum / total;  // mean log: zero at a root of Eq. 11
    if (g.norm() <= opt.tolerance || it >= opt.max_iterations) {
      break;
    }
    Vec3 step = (s.hessian / total).ldlt().solve(g);      // Newton step on Eq. 11
    if (!step.allFinite() || step.dot(g) <= 0) step = g;  // Karcher step
    double t = 1.0;
    Quat qn;
    LogStats sn;
    for (int k = 0; k < 60; ++k, t *= 0.5) {
      qn = (q * quat_from_rotvec(t * step)).normalized();
      sn = log_stats(set, qn);
      // Tiny steps are inside Newton's quadratic region, where the cost's
      // rounding hides the decrease: accept them.
      if (t * step.norm() < 1e-6 || sn.cost <= s.cost - 1e-4 * t * 2 * total * step.dot(g)) break;
    }
    q = qn;
    s = sn;
    if (t * step.norm() <= opt.tolerance) {
      out.iterations = it + 1;
      break;
    }
  }
  const double residual = (s.log_sum / total).norm();
  out.rotation = canonical(q);
  out.objective = s.cost;
  out.max_angle = s.max_angle;
  if (s.at_pi == 0 && residual <= 1e-10) {
    out.status = Status::ok;
  } else {
    std::ostringstream msg;
    msg << "no root of Eq. 11 after " << out.iterations << " iterations: |mean log| = " << residual;
    out.status = Status::not_converged;
    out.message = msg.str();
  }
  return out;
}

}  // namespace

RawResult ri_m(const RotationSet& set, const SolverOptions& options) {
  return minimize_globally(
      set, options, [&](const Quat& start) { return newton_log(set, start, options); }, true);
}

}  // namespace rotavg::detail
