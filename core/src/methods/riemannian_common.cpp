#include "methods/riemannian_common.hpp"

#include <cmath>
#include <sstream>

#include "rotavg/core/angles.hpp"

namespace rotavg::detail {

Mat3 half_squared_distance_hessian(const Relative& r) {
  const double a = r.norm;
  const double half = 0.5 * r.angle;
  double c;  // (t/2) cot(t/2)
  double k;  // (1 - c) / a^2, finite as a -> 0
  if (a < 1e-4) {
    c = 1.0 - half * half / 3.0;
    k = 1.0 / 3.0 + 2.0 * half * half / 15.0;
  } else {
    c = half * r.w / a;
    k = (1.0 - c) / (a * a);
  }
  return k * r.vec * r.vec.transpose() + c * Mat3::Identity();
}

Mat3 right_jacobian(const Vec3& phi) {
  const double t = phi.norm();
  Mat3 k;
  k << 0, -phi.z(), phi.y(), phi.z(), 0, -phi.x(), -phi.y(), phi.x(), 0;
  const double s = sinc(0.5 * t);
  const double a = 0.5 * s * s;  // (1 - cos t) / t^2
  const double b = t < 1e-3 ? 1.0 / 6.0 - t * t / 120.0 : (t - std::sin(t)) / (t * t * t);
  return Mat3::Identity() - a * k + b * k * k;
}

Vec3 wrap_rotvec(const Vec3& phi) {
  const double t = phi.norm();
  if (t <= kPi) return phi;
  return rotvec_from_quat(quat_from_rotvec(phi));
}

RawResult minimize_globally(const RotationSet& set, const SolverOptions& options,
                            SharedWork& starts,
                            const std::function<LocalSolution(const Quat&)>& local,
                            bool primary_failure_is_final) {
  LocalSolution best = local(starts.rva().rotation);
  int iterations = best.iterations;
  int tried = 1;
  const bool certified = best.status == Status::ok && best.max_angle < 0.5 * kPi;
  std::ostringstream note, caveat;
  if (!certified && !(primary_failure_is_final && best.status == Status::failed)) {
    std::vector<LocalSolution> reached;
    if (best.status == Status::ok) reached.push_back(best);
    for (const Quat& q : candidate_starts(set, 16, starts)) {
      if (cancelled(options)) {
        best = failed_solution("cancelled", 0);
        break;
      }
      LocalSolution s = local(q);
      iterations += s.iterations;
      ++tried;
      if (s.status != Status::ok) continue;
      reached.push_back(s);
      if (best.status != Status::ok || s.objective < best.objective * (1 - 1e-12)) best = s;
    }
    if (best.status == Status::ok && best.max_angle < 0.5 * kPi) {
      note << "global minimum (all samples within 90 deg of it)";
    } else if (best.status == Status::ok) {
      int same = 0;
      for (const LocalSolution& s : reached) {
        same += geodesic_distance(s.rotation, best.rotation) < 1e-8;
      }
      caveat << "global minimum not certified (a sample is " << best.max_angle * 180 / kPi
             << " deg away, >= 90): lowest of " << reached.size() << " converged starts out of "
             << tried << ", " << same << " of them reach it";
    }
  } else if (certified) {
    note << "global minimum (all samples within 90 deg of it)";
  }
  RawResult out;
  out.status = best.status;
  out.rotation = best.rotation;
  out.iterations = iterations;
  out.message = best.status == Status::ok ? note.str() : best.message;
  // `iterations` counts every start's iterations: say so where a message
  // quotes the count of one of them.
  if (tried > 1 && iterations != best.iterations && best.status != Status::ok) {
    out.message += " (" + std::to_string(iterations) + " iterations in all over " +
                   std::to_string(tried) + " starts)";
  }
  if (best.status == Status::ok && !caveat.str().empty()) out.warnings.push_back(caveat.str());
  return out;
}

std::vector<Quat> candidate_starts(const RotationSet& set, std::size_t extra_samples,
                                   SharedWork& estimates) {
  std::vector<Quat> starts;
  for (const RawResult* r : {&estimates.eu_svd(), &estimates.qaa()}) {
    if (r->status == Status::ok) starts.push_back(r->rotation);
  }
  const std::size_t n = set.size();
  const std::size_t k = std::min(n, extra_samples);
  for (std::size_t j = 0; j < k; ++j) starts.push_back(set.rotations[j * n / k]);
  return starts;
}

}  // namespace rotavg::detail
