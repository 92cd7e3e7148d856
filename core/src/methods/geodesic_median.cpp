// ri-l1: the geodesic L1 median, argmin sum_i w_i d(R, R_i), by Weiszfeld's
// iteration on SO(3) (Hartley et al., CVPR 2011), accelerated by Newton steps.
#include <Eigen/Cholesky>
#include <algorithm>
#include <limits>

#include "methods/damped_newton.hpp"
#include "methods/median_exact.hpp"
#include "methods/parallel_sum.hpp"
#include "rotavg/core/angles.hpp"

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

// Weiszfeld steps on SO(3), replaced by Newton steps on the sum of distances
// where those descend, q <- q exp(step).
struct WeiszfeldNewton : QuatCoordinates {
  const RotationSet& set;
  const double total = total_weight(set);
  static constexpr LineSearch line_search{40, 1e-9, false};

  L1Stats evaluate(const Quat& q) const { return l1_stats(set, q); }

  Proposal propose(const Quat&, const L1Stats& s, int) const {
    const double g = s.unit_sum.norm();
    // Optimality: 0 is in the subdifferential, |sum w_i u_i| <= coincident weight,
    // up to the rounding of the u_i (so samples 1e-9 rad apart converge too).
    if (g <= s.coincident_weight + 1e-12 * total + unit_sum_noise(s.inverse_sum) && s.at_pi == 0) {
      return Proposal::stop(Proposal::Kind::stationary);
    }
    if (s.inverse_sum == 0) return Proposal::stop(Proposal::Kind::stalled);
    // Weiszfeld step, shortened at a data point as by Vardi & Zhang (2000).
    const Vec3 weiszfeld = s.unit_sum / s.inverse_sum * (1.0 - s.coincident_weight / g);
    Vec3 step = weiszfeld;
    if (s.coincident_weight == 0) {
      const Vec3 newton = s.hessian.ldlt().solve(s.unit_sum);
      if (newton.allFinite() && newton.dot(s.unit_sum) > 0) step = newton;
    }
    Proposal p = Proposal::descend(step, s.unit_sum, 1.0);  // -grad = sum w_i u_i
    p.fallback = weiszfeld;  // Newton keeps failing after 4 halvings: fall back
    p.fallback_after = 4;
    // "Tiny" is relative to the mean distance to the samples.
    p.tiny = std::min(line_search.tiny, 1e-6 * s.cost / total);
    return p;
  }

  Verdict verdict(const L1Stats& s, LoopEnd end) const {
    const double g = s.unit_sum.norm();
    // A step below tolerance is optimal with a looser subgradient test.
    const bool optimal = end == LoopEnd::stationary ||
                         (end == LoopEnd::small_step &&
                          g <= s.coincident_weight + 1e-9 * total + unit_sum_noise(s.inverse_sum));
    return {optimal && s.at_pi == 0,
            "Weiszfeld iteration did not reach the median",
            "|sum w u| / W",
            g / total,
            {}};
  }
};

}  // namespace

RawResult ri_l1(const RotationSet& set, const SolverOptions& options, SharedWork& starts) {
  // Each start's iteration, finished off exactly where the median is a sample.
  const auto local = [&](const RotationSet& on, const Quat& start) {
    const WeiszfeldNewton method{{}, on};
    LocalSolution s = damped_newton(method, start, options);
    if (s.status == Status::failed) return s;
    const double mean_distance = s.status == Status::ok ? s.objective / method.total : kPi;
    if (const std::optional<Quat> vertex =
            median_at_nearest_sample(on, s.rotation, mean_distance)) {
      const L1Stats at = l1_stats(on, *vertex);
      s.status = Status::ok;
      s.message.clear();
      s.rotation = *vertex;
      s.objective = at.cost;
      s.max_angle = at.max_angle;
    }
    return s;
  };
  RawResult out = minimize_globally(set, options, starts, local, false);
  if (out.status == Status::failed) return out;
  if (const std::optional<MedianArc> arc = median_arc(set)) {
    if (out.status != Status::ok) out.message.clear();  // the arc is the answer, found exactly
    out.status = Status::ok;
    out.rotation = arc->midpoint;
    out.warnings.push_back(arc->caveat);
  }
  return out;
}

}  // namespace rotavg::detail
