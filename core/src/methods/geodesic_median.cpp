// ri-l1: the geodesic L1 median, argmin sum_i w_i d(R, R_i), by Weiszfeld's
// iteration on SO(3) (Hartley et al., CVPR 2011), accelerated by Newton steps.
#include <Eigen/Cholesky>
#include <sstream>

#include "methods/parallel_sum.hpp"
#include "methods/riemannian_common.hpp"

namespace rotavg::detail {
namespace {

// Below this angle a sample coincides with the estimate: its distance is not
// differentiable there and it enters through the subgradient condition.
constexpr double kCoincident = 1e-12;

struct L1Stats {
  Vec3 unit_sum = Vec3::Zero();  // sum w_i u_i over non-coincident samples: -grad
  Mat3 hessian = Mat3::Zero();   // sum w_i Hess d_i = sum w_i (c_i / t_i)(I - u_i u_i^T)
  double inverse_sum = 0;        // sum w_i / t_i: Weiszfeld's step scale
  double cost = 0;               // sum w_i t_i
  double coincident_weight = 0;
  double max_angle = 0;
  long long at_pi = 0;
  L1Stats& operator+=(const L1Stats& o) {
    unit_sum += o.unit_sum, hessian += o.hessian, inverse_sum += o.inverse_sum;
    cost += o.cost, coincident_weight += o.coincident_weight, at_pi += o.at_pi;
    max_angle = std::max(max_angle, o.max_angle);
    return *this;
  }
};

L1Stats l1_stats(const RotationSet& set, const Quat& q) {
  const Quat* qs = set.rotations.data();
  return parallel_sum(set.size(), L1Stats{}, [&](std::size_t i, L1Stats& s) {
    const double w = set.weight(i);
    if (w == 0) return;
    const Relative r = relative(q, qs[i]);
    s.max_angle = std::max(s.max_angle, r.angle);
    s.cost += w * r.angle;
    if (r.angle < kCoincident) {
      s.coincident_weight += w;
      return;
    }
    const double a = r.norm;
    const Vec3 u = r.vec / a;
    if (r.w < kCutLocusW) {  // at pi: any direction lowers d_i; one-sided pull
      ++s.at_pi;
      s.unit_sum += w * u;
      s.inverse_sum += w / r.angle;
      return;
    }
    s.unit_sum += w * u;
    s.inverse_sum += w / r.angle;
    const double c = 0.5 * r.angle * r.w / a;  // (t/2) cot(t/2)
    s.hessian += (w * c / r.angle) * (Mat3::Identity() - u * u.transpose());
  });
}

LocalSolution weiszfeld_newton(const RotationSet& set, const Quat& start,
                               const SolverOptions& opt) {
  const double total = total_weight(set);
  LocalSolution out;
  Quat q = start;
  L1Stats s = l1_stats(set, q);
  bool optimal = false;
  for (int it = 0;; ++it) {
    out.iterations = it;
    if (cancelled(opt)) return cancelled_solution(it);
    const double g = s.unit_sum.norm();
    // Optimality: 0 is in the subdifferential, |sum w_i u_i| <= coincident weight.
    if (g <= s.coincident_weight + 1e-12 * total && s.at_pi == 0) {
      optimal = true;
      break;
    }
    if (it >= opt.max_iterations || s.inverse_sum == 0) break;
    // Weiszfeld step, shortened at a data point as by Vardi & Zhang (2000).
    const Vec3 weiszfeld = s.unit_sum / s.inverse_sum * (1.0 - s.coincident_weight / g);
    Vec3 step = weiszfeld;
    if (s.coincident_weight == 0) {
      const Vec3 newton = s.hessian.ldlt().solve(s.unit_sum);
      if (newton.allFinite() && newton.dot(s.unit_sum) > 0) step = newton;
    }
    double t = 1.0;
    Quat qn;
    L1Stats sn;
    bool accepted = false;
    for (int k = 0; k < 40; ++k, t *= 0.5) {
      qn = (q * quat_from_rotvec(t * step)).normalized();
      sn = l1_stats(set, qn);
      if (sn.cost <= s.cost - 1e-4 * t * step.dot(s.unit_sum) || t * step.norm() < 1e-9) {
        accepted = true;
        break;
      }
      if (k == 3 && step != weiszfeld) {  // Newton keeps failing: fall back
        step = weiszfeld;
        t = 2.0;
      }
    }
    if (!accepted) break;
    q = qn;
    s = sn;
    if (t * step.norm() <= opt.tolerance) {
      out.iterations = it + 1;
      optimal = s.unit_sum.norm() <= s.coincident_weight + 1e-9 * total;
      break;
    }
  }
  out.rotation = canonical(q);
  out.objective = s.cost;
  out.max_angle = s.max_angle;
  if (optimal && s.at_pi == 0) {
    out.status = Status::ok;
  } else {
    std::ostringstream msg;
    msg << "Weiszfeld iteration did not reach the median after " << out.iterations
        << " iterations: |sum w u| / W = " << s.unit_sum.norm() / total;
    out.status = Status::not_converged;
    out.message = msg.str();
  }
  return out;
}

}  // namespace

RawResult ri_l1(const RotationSet& set, const SolverOptions& options) {
  return minimize_globally(
      set, options, [&](const Quat& start) { return weiszfeld_newton(set, start, options); },
      false);
}

}  // namespace rotavg::detail
