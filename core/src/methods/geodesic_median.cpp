// ri-l1: the geodesic L1 median, argmin sum_i w_i d(R, R_i), by Weiszfeld's
// iteration on SO(3) (Hartley et al., CVPR 2011), accelerated by Newton steps.
#include <Eigen/Cholesky>
#include <algorithm>
#include <limits>

#include "methods/damped_newton.hpp"
#include "methods/l1_stats.hpp"
#include "methods/median_exact.hpp"
#include "methods/parallel_sum.hpp"
#include "rotavg/core/angles.hpp"

namespace rotavg::detail {
namespace {

L1Stats set_l1_stats(const RotationSet& set, const Quat& q) {
  const double* weights = set.weighted() ? set.weights.data() : nullptr;
  return parallel_block_sum(set.size(), L1Stats{}, [&](std::size_t begin, std::size_t end) {
    return l1_stats(set.rotations.data(), weights, begin, end, q);
  });
}

// Weiszfeld steps on SO(3), replaced by Newton steps on the sum of distances
// where those descend, q <- q exp(step).
struct WeiszfeldNewton : QuatCoordinates {
  const RotationSet& set;
  const double total = total_weight(set);
  static constexpr LineSearch line_search{40, 1e-9, false};

  L1Stats evaluate(const Quat& q) const { return set_l1_stats(set, q); }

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
      const L1Stats at = set_l1_stats(on, *vertex);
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
