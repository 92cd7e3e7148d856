// ri-m: the Riemannian mean as the root of sum_i log(R_i^T R) = 0 (Eq. 10-11),
// solved by Newton's method in the tangent space with the principal log.
#include <Eigen/Cholesky>
#include <sstream>

#include "methods/damped_newton.hpp"
#include "methods/log_stats.hpp"
#include "methods/parallel_sum.hpp"

namespace rotavg::detail {
namespace {

LogStats set_log_stats(const RotationSet& set, const Quat& q) {
  const double* weights = set.weighted() ? set.weights.data() : nullptr;
  return parallel_block_sum(set.size(), LogStats{}, [&](std::size_t begin, std::size_t end) {
    return log_stats(set.rotations.data(), weights, begin, end, q);
  });
}

// Newton on Eq. 11 in body coordinates, q <- q exp(step).
struct LogNewton : QuatCoordinates {
  const RotationSet& set;
  const SolverOptions& opt;
  const double total = total_weight(set);
  static constexpr LineSearch line_search{60, 1e-6, true};

  LogStats evaluate(const Quat& q) const { return set_log_stats(set, q); }

  Proposal propose(const Quat&, const LogStats& s, int it) const {
    if (s.at_pi > 0) {
      std::ostringstream msg;
      msg << "principal logarithm of R_i^T R does not exist: sample " << s.at_pi_index + 1
          << " is at relative angle pi from the estimate at iteration " << it;
      return Proposal::stop(Proposal::Kind::failed, msg.str());
    }
    const Vec3 g = s.log_sum / total;  // mean log: zero at a root of Eq. 11
    if (g.norm() <= opt.tolerance) return Proposal::stop(Proposal::Kind::stationary);
    Vec3 step = (s.hessian / total).ldlt().solve(g);      // Newton step on Eq. 11
    if (!step.allFinite() || step.dot(g) <= 0) step = g;  // Karcher step
    return Proposal::descend(step, g, 2 * total);         // grad of Eq. 10 = -2 W g
  }

  Verdict verdict(const LogStats& s, LoopEnd) const {
    const double residual = (s.log_sum / total).norm();
    return {s.at_pi == 0 && residual <= 1e-10, "no root of Eq. 11", "|mean log|", residual, {}};
  }
};

}  // namespace

RawResult ri_m(const RotationSet& set, const SolverOptions& options, SharedWork& starts) {
  // A failure from rva is final: the principal log broke down on the paper's path.
  // rva is nearer a mean than any given start: SolverOptions::start is not used.
  SolverOptions o = options;
  o.start.reset();
  const auto local = [&](const RotationSet& on, const Quat& start) {
    return damped_newton(LogNewton{{}, on, o}, start, o);
  };
  return minimize_globally(set, o, starts, local, true);
}

}  // namespace rotavg::detail
