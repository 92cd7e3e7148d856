// Pieces shared by the iterative Riemannian methods (ri-m, ri-rv, ri-l1):
// the per-sample tangent geometry, the right Jacobian and the multi-start
// driver that certifies a global minimum where it can. The damped Newton loop
// itself is in damped_newton.hpp.
#pragma once

#include <functional>
#include <string>
#include <utility>

#include "methods/method_impl.hpp"

namespace rotavg::detail {

// A sample closer than this to angle pi from the estimate sits on its cut
// locus: the principal log does not exist and the distance is not smooth.
constexpr double kCutLocusW = 1e-12;  // |w| of the relative quaternion

// Hessian of (1/2) d^2 at the estimate in body coordinates for one sample at
// relative quaternion (vec, w): u u^T + (t/2) cot(t/2) (I - u u^T), t = angle.
Mat3 half_squared_distance_hessian(const Relative& r);

// R(phi + dphi) = R(phi) exp(Jr(phi) dphi).
Mat3 right_jacobian(const Vec3& phi);

// Maps a rotation vector to the equivalent one with norm <= pi.
Vec3 wrap_rotvec(const Vec3& phi);

struct LocalSolution {
  Status status = Status::failed;
  std::string message;
  Quat rotation = Quat::Identity();
  int iterations = 0;
  double objective = 0.0;  // value of the method's cost at `rotation`
  double max_angle = 0.0;  // largest geodesic angle to a sample
};

inline bool cancelled(const SolverOptions& o) {
  return o.cancel != nullptr && o.cancel->load(std::memory_order_relaxed);
}
inline LocalSolution failed_solution(std::string message, int iterations) {
  LocalSolution s;
  s.status = Status::failed;
  s.message = std::move(message);
  s.iterations = iterations;
  return s;
}

// A method's local solver: minimises its cost over `on` (the set, or a
// subsample of it) from `start`.
using LocalSolver = std::function<LocalSolution(const RotationSet& on, const Quat& start)>;

// Runs `local` from the paper's start (rva, taken from `starts`). Where the
// solution is not certified as the global minimum (some sample pi/2 or more
// away; Afsari's bound for SO(3)) it also starts from the other estimates and
// samples and keeps the lowest cost; on large sets those starts are screened
// on a strided subsample and only the distinct, competitive basins refined on
// all samples (global_minimum.cpp). `primary_failure_is_final`: a failure
// from the first start is the answer (ri-m reports that its principal log broke down).
RawResult minimize_globally(const RotationSet& set, const SolverOptions& options,
                            SharedWork& starts, const LocalSolver& local,
                            bool primary_failure_is_final);

// From a start already near the answer (ri-trim's previous mean): `local` once,
// and when that is certified it is the answer minimize_globally would give; else
// minimize_globally itself.
RawResult minimize_from(const RotationSet& set, const Quat& start, const SolverOptions& options,
                        const LocalSolver& local);

}  // namespace rotavg::detail
