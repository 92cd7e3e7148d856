// Internal entry points of the averaging methods. `average()` validates the
// input, times the call and fills id and residuals; these fill the rest.
#pragma once

#include <cmath>
#include <optional>
#include <string_view>
#include <vector>

#include "methods/fast_math.hpp"
#include "rotavg/core/methods.hpp"

namespace rotavg::detail {

struct RawResult {
  Status status = Status::failed;
  std::string message;
  Quat rotation = Quat::Identity();
  int iterations = 0;
};

RawResult eu_svd(const RotationSet& set);
RawResult eu_pd(const RotationSet& set);
RawResult qaa(const RotationSet& set);
RawResult rva(const RotationSet& set);

// The estimates the iterative methods start from (rva, as the paper does) and
// try next (eu-svd, qaa), each computed on first use. `average_all` shares one
// set across its methods so that each is computed once.
class StartEstimates {
 public:
  explicit StartEstimates(const RotationSet& set) : set_(set) {}
  const RawResult& rva() { return get(rva_, &detail::rva); }
  const RawResult& eu_svd() { return get(eu_svd_, &detail::eu_svd); }
  const RawResult& qaa() { return get(qaa_, &detail::qaa); }
  // Keeps `result` of method `id` run on the same set, if it is one of these.
  void offer(std::string_view id, const RawResult& result);

 private:
  const RawResult& get(std::optional<RawResult>& slot, RawResult (*method)(const RotationSet&));
  const RotationSet& set_;
  std::optional<RawResult> rva_, eu_svd_, qaa_;
};

RawResult ri_m(const RotationSet& set, const SolverOptions& options, StartEstimates& starts);
RawResult ri_rv(const RotationSet& set, const SolverOptions& options, StartEstimates& starts);
RawResult ri_l1(const RotationSet& set, const SolverOptions& options, StartEstimates& starts);

// Weighted arithmetic mean of the rotation matrices, sum w_i R_i / sum w_i.
Mat3 arithmetic_mean_matrix(const RotationSet& set);
double total_weight(const RotationSet& set);

// Quaternion of the principal log map of q* q_i: the sample seen from q.
struct Relative {
  Vec3 vec;      // vector part of the canonical relative quaternion (w >= 0)
  double w;      // its scalar part, >= 0
  double norm;   // |vec| = sin(angle / 2)
  double angle;  // geodesic angle, [0, pi]
};
inline Relative relative(const Quat& q, const Quat& qi) {
  const Quat r = q.conjugate() * qi;
  const double sign = r.w() < 0 ? -1.0 : 1.0;
  Relative out;
  out.vec = sign * r.vec();
  out.w = sign * r.w();
  out.norm = out.vec.norm();
  out.angle = 2.0 * atan2_nonneg(out.norm, out.w);
  return out;
}

// Principal log of the relative rotation: angle * vec / |vec|.
inline Vec3 relative_log(const Relative& r) {
  return r.norm < 1e-8 ? Vec3(r.vec * (2.0 / r.w)) : Vec3(r.vec * (r.angle / r.norm));
}

// angle / sin(angle) from the relative quaternion, sin(angle) = 2 |vec| w.
inline double relative_angle_over_sin(const Relative& r) {
  return r.norm < 1e-4 ? 1.0 + r.angle * r.angle / 6.0 : r.angle / (2.0 * r.norm * r.w);
}

// Further starts for the global minimum: eu-svd and qaa where they succeed,
// then `extra_samples` evenly strided samples.
std::vector<Quat> candidate_starts(const RotationSet& set, std::size_t extra_samples,
                                   StartEstimates& estimates);

}  // namespace rotavg::detail
