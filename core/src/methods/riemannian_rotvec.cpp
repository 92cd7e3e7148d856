// ri-rv: the Riemannian mean (Eq. 14) in rotation-vector coordinates, from the
// paper's gradient (Eq. 15-16) by a damped Newton solve of Eq. 18.
#include <Eigen/Cholesky>
#include <string>

#include "methods/damped_newton.hpp"
#include "methods/parallel_sum.hpp"
#include "methods/rotvec_stats.hpp"
#include "rotavg/core/angles.hpp"
#include "rotavg/core/riemannian_gradient.hpp"

namespace rotavg {

EstimateTerms estimate_terms(const Vec3& phi) {
  EstimateTerms e;
  const double t = phi.norm();
  e.angle = t;
  e.axis = t > 0 ? Vec3(phi / t) : Vec3(1, 0, 0);  // any axis: its terms vanish at t = 0
  e.cos_t = std::cos(t);
  e.sin_t = std::sin(t);
  e.sinc_t = sinc(t);
  const double h = sinc(0.5 * t);
  e.a1 = t * h * h;  // 2 (1 - cos t) / t
  if (t < 0.05) {    // sin t - 2 (1 - cos t) / t, series against cancellation
    const double t2 = t * t, t3 = t2 * t;
    e.a3 = t3 * (-1.0 / 12 + t2 * (1.0 / 180 + t2 * (-1.0 / 6720 + t2 / 453600)));
  } else {
    e.a3 = e.sin_t - e.a1;
  }
  e.a4 = e.cos_t - e.sinc_t;  // cos t - sin t / t
  return e;
}

// Eq. 16 for one sample, as the serial eq18_sum (tests) uses it; the kernel
// (rotvec_stats.cpp) writes the same terms for its lanes.
Vec3 g_vector(const EstimateTerms& e, const Quat& sample) {
  // Sample terms from the canonical quaternion (w >= 0): 1 - cos phi_i = 2|v|^2,
  // sin phi_i f_i = 2 w v, 1 + cos phi_i = 2 w^2. Exact at phi_i = 0 and pi.
  const double sign = sample.w() < 0 ? -1.0 : 1.0;
  const double w = sign * sample.w();
  const Vec3 v = sign * sample.vec();
  const double vf = v.dot(e.axis);
  // Eq. 16
  return (2.0 * e.a1 * vf + 4.0 * e.sinc_t * w) * v +
         (2.0 * e.a3 * vf * vf - 2.0 * w * w * e.sin_t + 4.0 * w * vf * e.a4) * e.axis;
}

double angle_over_sin(double angle) {
  return angle < 1e-4 ? 1.0 + angle * angle / 6.0 : angle / std::sin(angle);
}

Vec3 eq18_sum(const RotationSet& set, const Vec3& phi) {
  const EstimateTerms e = estimate_terms(phi);
  const Quat q = quat_from_rotvec(phi);
  Vec3 sum = Vec3::Zero();
  for (std::size_t i = 0; i < set.size(); ++i) {
    const detail::Relative r = detail::relative(q, set.rotations[i]);
    if (r.w < detail::kCutLocusW) continue;
    sum += set.weight(i) * angle_over_sin(r.angle) * g_vector(e, set.rotations[i]);
  }
  return sum;
}

namespace detail {
namespace {

RvStats set_rv_stats(const RotationSet& set, const Vec3& phi) {
  const EstimateTerms e = estimate_terms(phi);
  const Quat q = quat_from_rotvec(phi);
  const double* weights = set.weighted() ? set.weights.data() : nullptr;
  return parallel_block_sum(set.size(), RvStats{}, [&](std::size_t begin, std::size_t end) {
    return rotvec_stats(set.rotations.data(), weights, begin, end, q, e);
  });
}

// Damped Newton on Eq. 18 in rotation-vector coordinates, phi <- phi + step.
struct RotvecNewton {
  const RotationSet& set;
  const SolverOptions& opt;
  const double total = total_weight(set);
  static constexpr LineSearch line_search{60, 1e-6, true};

  using Point = Vec3;
  static Vec3 from_rotation(const Quat& q) { return rotvec_from_quat(q); }
  static Vec3 trial(const Vec3& phi, const Vec3& dphi) { return phi + dphi; }
  static Vec3 settle(const Vec3& phi) { return wrap_rotvec(phi); }
  static Quat rotation(const Vec3& phi) { return quat_from_rotvec(phi); }
  RvStats evaluate(const Vec3& phi) const { return set_rv_stats(set, phi); }

  Proposal propose(const Vec3& phi, const RvStats& s, int) const {
    const Mat3 jr = right_jacobian(phi);
    // -grad f: Eq. 18, plus the one-sided pull of samples on the cut locus.
    const Vec3 F = (s.eq18 + 2.0 * jr.transpose() * s.cut_sum) / total;
    if (F.norm() <= opt.tolerance && s.at_pi == 0) {
      return Proposal::stop(Proposal::Kind::stationary);
    }
    // Newton on Eq. 18: Hess_phi f = 2 Jr^T H Jr at a stationary point.
    const Mat3 h = 2.0 * jr.transpose() * (s.hessian / total) * jr;
    Vec3 step = h.ldlt().solve(F);
    if (!step.allFinite() || step.dot(F) <= 0) step = 0.5 * F;  // steepest descent
    return Proposal::descend(step, F, total);                   // -grad f = W F
  }

  Verdict verdict(const RvStats& s, LoopEnd) const {
    const double residual = (s.eq18 / total).norm();
    Verdict v{s.at_pi == 0 && residual <= 1e-10, "no root of Eq. 18", "|sum| / W", residual, {}};
    if (s.at_pi) v.note = "; " + std::to_string(s.at_pi) + " sample(s) at relative angle pi";
    return v;
  }
};

}  // namespace

RawResult ri_rv(const RotationSet& set, const SolverOptions& options, SharedWork& starts) {
  // rva is nearer a mean than any given start (it differs by O(spread^3); the
  // bootstrap's estimate by the sampling error): SolverOptions::start is not used.
  SolverOptions o = options;
  o.start.reset();
  const auto local = [&](const RotationSet& on, const Quat& start) {
    return damped_newton(RotvecNewton{on, o}, start, o);
  };
  return minimize_globally(set, o, starts, local, false);
}

RawResult ri_rv_from(const RotationSet& set, const Quat& start, const SolverOptions& options) {
  return minimize_from(set, start, options, [&](const RotationSet& on, const Quat& from) {
    return damped_newton(RotvecNewton{on, options}, from, options);
  });
}

}  // namespace detail
}  // namespace rotavg
