// Internal entry points of the averaging methods. `average()` validates the
// input, times the call and fills id and residuals; these fill the rest.
#pragma once

#include <cmath>
#include <optional>
#include <string_view>
#include <vector>

#include "methods/fast_math.hpp"
#include "methods/moments.hpp"
#include "rotavg/core/methods.hpp"

namespace rotavg::detail {

struct RawResult {
  Status status = Status::failed;
  std::string message;                // the reason when not ok; a note when ok
  std::vector<std::string> warnings;  // caveats on an ok result
  Quat rotation = Quat::Identity();
  std::optional<Vec3> axis;  // set by an axis-only method (hinge-axis) instead of rotation
  int iterations = 0;
};

RawResult eu_svd(const QuatMoments& moments);
RawResult eu_pd(const QuatMoments& moments);
RawResult qaa(const RotationSet& set);
RawResult rva(const RotationSet& set);

// What several methods need of one set, each computed on first use:
// the quaternion moments (eu-svd, eu-pd, the spread check) and the estimates
// the iterative methods start from (rva, as the paper does) and try next
// (eu-svd, qaa). `average_all` shares one of these across its methods.
class SharedWork {
 public:
  explicit SharedWork(const RotationSet& set) : set_(set) {}
  const QuatMoments& moments();
  // Sentences for every method's result when the set has no meaningful mean.
  const std::vector<std::string>& spread_warnings();
  const RawResult& rva() {
    return get(rva_, [](SharedWork& w) { return detail::rva(w.set_); });
  }
  const RawResult& eu_svd() {
    return get(eu_svd_, [](SharedWork& w) { return detail::eu_svd(w.moments()); });
  }
  const RawResult& qaa() {
    return get(qaa_, [](SharedWork& w) { return detail::qaa(w.set_); });
  }
  // Keeps `result` of method `id` run on the same set, if it is one of these.
  void offer(std::string_view id, const RawResult& result);

 private:
  const RawResult& get(std::optional<RawResult>& slot, RawResult (*method)(SharedWork&));
  const RotationSet& set_;
  std::optional<QuatMoments> moments_;
  std::optional<std::vector<std::string>> spread_warnings_;
  std::optional<RawResult> rva_, eu_svd_, qaa_;
};

RawResult ri_m(const RotationSet& set, const SolverOptions& options, SharedWork& starts);
RawResult ri_rv(const RotationSet& set, const SolverOptions& options, SharedWork& starts);
// ri-rv from a start near the answer; the global search only when it is not certified.
RawResult ri_rv_from(const RotationSet& set, const Quat& start, const SolverOptions& options);
RawResult ri_l1(const RotationSet& set, const SolverOptions& options, SharedWork& starts);
// The robust trimmed geodesic mean (robust_mean.cpp); it runs ri_rv on its inliers.
RawResult ri_trim(const RotationSet& set, const SolverOptions& options, SharedWork& work);
// The direct fixed-axis fit (hinge_axis.cpp): an axis, no rotation.
RawResult hinge_axis(const RotationSet& set, const SolverOptions& options, SharedWork& work);

// A row of the one method table (catalog.cpp): what the method is, and how to run it.
struct MethodEntry {
  MethodInfo info;
  RawResult (*run)(const RotationSet& set, const SolverOptions& options, SharedWork& work);
};
const std::vector<MethodEntry>& method_table();
const MethodEntry* find_entry(std::string_view id);  // nullptr for an unknown id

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

// Further starts for the global minimum: eu-svd and qaa where they succeed,
// then `extra_samples` evenly strided samples.
std::vector<Quat> candidate_starts(const RotationSet& set, std::size_t extra_samples,
                                   SharedWork& estimates);

}  // namespace rotavg::detail
