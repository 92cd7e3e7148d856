// The damped Newton loop shared by the iterative Riemannian methods (ri-m,
// ri-rv, ri-l1): cancel flag, iteration limit, Armijo backtracking with its
// acceptance of tiny steps, and the final status and message. Each method
// supplies only its math: what it sums at a point and its step rule.
#pragma once

#include <string>
#include <utility>

#include "methods/riemannian_common.hpp"

namespace rotavg::detail {

// How the backtracking line search halves a step.
struct LineSearch {
  int trials;      // halvings tried before giving up on the step
  double tiny;     // a step shorter than this (radians) is accepted as it is
  bool keep_last;  // after `trials` rejections: move to the last trial (or stop)
};

// A method's step rule at the current point: a step, or why there is none.
struct Proposal {
  // stationary: converged here; stalled: no step to take (the verdict decides);
  // failed: the method cannot go on (status failed, `failure` the reason).
  enum class Kind { step, stationary, stalled, failed };
  Kind kind = Kind::step;
  Vec3 step = Vec3::Zero();
  // -grad cost = scale * descent: Armijo asks the cost to drop by at least
  // 1e-4 * t * scale * step.descent for the step length t.
  Vec3 descent = Vec3::Zero();
  double scale = 1.0;
  // After `fallback_after` rejected trials (0: never) restart the search at
  // full length along `fallback`, unless that is the step already.
  Vec3 fallback = Vec3::Zero();
  int fallback_after = 0;
  // A step shorter than this is accepted as it is; negative: line_search.tiny.
  // Methods whose data may be spread over far less than line_search.tiny set
  // it to their own scale.
  double tiny = -1;
  std::string failure;  // Kind::failed: the reason, reported as the status message

  static Proposal descend(const Vec3& step, const Vec3& descent, double scale) {
    Proposal p;
    p.step = step, p.descent = descent, p.scale = scale;
    return p;
  }
  static Proposal stop(Kind kind, std::string failure = {}) {
    Proposal p;
    p.kind = kind, p.failure = std::move(failure);
    return p;
  }
};

// Why the loop ended, for the method's verdict.
enum class LoopEnd { stationary, small_step, iteration_limit, stalled };

// A method's verdict on where the loop ended. When not converged the message
// reads "<what> after <n> iterations: <measure> = <value><note>".
struct Verdict {
  bool converged = false;
  const char* what = "";
  const char* measure = "";
  double value = 0.0;
  std::string note;
};

// Status and message of `out` from the method's verdict after `out.iterations`.
void apply_verdict(const Verdict& v, LocalSolution& out);

// Coordinates for methods that iterate on the quaternion itself, stepping
// q <- q exp(dx) in body coordinates.
struct QuatCoordinates {
  using Point = Quat;
  static Quat from_rotation(const Quat& q) { return q; }
  static Quat trial(const Quat& q, const Vec3& dx) {
    return (q * quat_from_rotvec(dx)).normalized();
  }
  static Quat settle(const Quat& q) { return q; }
  static Quat rotation(const Quat& q) { return q; }
};

// Minimises a method's cost from `start`. `Method` provides (see
// riemannian_log.cpp for the plainest one):
//   Point, from_rotation, trial, settle, rotation: its coordinates (QuatCoordinates)
//   Stats evaluate(const Point&): the sums at a point, with .cost and .max_angle
//   Proposal propose(const Point&, const Stats&, int iteration): the step rule
//   Verdict verdict(const Stats&, LoopEnd): converged, or why not
//   LineSearch line_search
template <class Method>
LocalSolution damped_newton(const Method& m, const Quat& start, const SolverOptions& opt) {
  typename Method::Point x = m.from_rotation(start);
  auto s = m.evaluate(x);
  LoopEnd end = LoopEnd::iteration_limit;
  int iterations = 0;
  for (int it = 0;; ++it) {
    iterations = it;
    if (cancelled(opt)) return failed_solution("cancelled", it);
    const Proposal p = m.propose(x, s, it);
    if (p.kind == Proposal::Kind::failed) return failed_solution(p.failure, it);
    if (p.kind == Proposal::Kind::stationary) {
      end = LoopEnd::stationary;
      break;
    }
    if (it >= opt.max_iterations) break;
    if (p.kind == Proposal::Kind::stalled) {
      end = LoopEnd::stalled;
      break;
    }
    Vec3 step = p.step;
    double t = 1.0;
    typename Method::Point xn = x;
    decltype(s) sn = s;
    bool accepted = false;
    const double tiny = p.tiny >= 0 ? p.tiny : m.line_search.tiny;
    for (int k = 0; k < m.line_search.trials; ++k, t *= 0.5) {
      if (cancelled(opt)) return failed_solution("cancelled", it);  // each trial is a pass
      xn = m.trial(x, t * step);
      sn = m.evaluate(xn);
      // Tiny steps are inside Newton's quadratic region, where the cost's
      // rounding hides the decrease: accept them.
      if (t * step.norm() < tiny || sn.cost <= s.cost - 1e-4 * t * p.scale * step.dot(p.descent)) {
        accepted = true;
        break;
      }
      if (k + 1 == p.fallback_after && step != p.fallback) {
        step = p.fallback;
        t = 2.0;  // the next trial is the fallback at full length
      }
    }
    if (!accepted && !m.line_search.keep_last) {
      end = LoopEnd::stalled;
      break;
    }
    x = m.settle(xn);
    s = sn;
    if (t * step.norm() <= opt.tolerance) {
      iterations = it + 1;
      end = LoopEnd::small_step;
      break;
    }
  }
  LocalSolution out;
  out.iterations = iterations;
  out.rotation = canonical(m.rotation(x));
  out.objective = s.cost;
  out.max_angle = s.max_angle;
  apply_verdict(m.verdict(s, end), out);
  return out;
}

// minimize_globally (riemannian_common.hpp) with damped_newton as the local solver.
template <class Method>
RawResult minimize_globally(const Method& m, const RotationSet& set, const SolverOptions& opt,
                            SharedWork& starts, bool primary_failure_is_final) {
  return minimize_globally(
      set, opt, starts, [&](const Quat& start) { return damped_newton(m, start, opt); },
      primary_failure_is_final);
}

}  // namespace rotavg::detail
