// The damped Newton loop shared by the iterative Riemannian methods (ri-m,
// ri-rv, ri-l1): cancel flag, iteration limit, Armijo backtracking with its
// acceptance of tiny steps, and the final status and message. Each method
// supplies only its math: what it sums at a point and its step rule.
#pragma once

#include <algorithm>
#include <string>
#include <utility>

#include "methods/riemannian_common.hpp"
#include "rotavg/core/angles.hpp"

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

// The model's curvature misses the negative curvature a sample's distance
// has where it crosses the cut locus (angle pi): with many samples far away
// (outliers) each full step then covers only a fraction of the way and the
// iteration converges linearly. The gradient after the step measures the
// true curvature along it (a secant test, as quasi-Newton methods do); where
// it is far below the model's, the next step is lengthened by their ratio.
// Where the model is right (every sample within pi/2) nothing changes.
class StepStretch {
 public:
  static constexpr double kLocalStep = 0.1;  // rad
  // A shorter step crosses the cut loci of only a few samples, whose gradient
  // jumps then swamp the secant: stretching it made ri-rv bounce near its
  // minimum (12 passes instead of 9 at 10^6 samples, half of them outliers).
  static constexpr double kNoisyStep = 1e-4;  // rad

  // The factor for the step proposed with `descent` (= -grad / scale) now.
  double factor(const Vec3& descent) const {
    // Far from a minimum the cost is not quadratic and no secant says much.
    const double length = last_step_.norm();
    if (length < kNoisyStep || length > kLocalStep) return 1.0;
    const double model = last_step_.dot(last_descent_) * last_factor_;  // s.H s, H s = f g
    const double seen = last_step_.dot(last_descent_ - descent);
    if (!(model > 0) || !(seen > 0)) return 1.0;
    const double ratio = model / seen;  // model curvature / secant curvature
    return ratio > 1.5 ? std::min(ratio, 8.0) : 1.0;
  }
  // A step taken whole (zero: none, or shortened) from where -grad / scale was `descent`.
  void remember(const Vec3& step, const Vec3& descent, double factor) {
    last_step_ = step, last_descent_ = descent, last_factor_ = factor;
  }

 private:
  Vec3 last_step_ = Vec3::Zero();
  Vec3 last_descent_ = Vec3::Zero();
  double last_factor_ = 1.0;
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
  StepStretch stretch;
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
    // Only samples beyond pi/2 can cross the cut locus within a step.
    const double longer = s.max_angle > 0.5 * kPi ? stretch.factor(p.descent) : 1.0;
    Vec3 step = longer * p.step;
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
    stretch.remember(t == 1.0 && accepted ? step : Vec3::Zero(), p.descent, longer);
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

}  // namespace rotavg::detail
