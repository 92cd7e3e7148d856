// Entry points of the confidence regions: options, dispatch by kind, and the
// regions of a whole list of results.
#include "rotavg/core/confidence.hpp"

#include <algorithm>
#include <stdexcept>

#include "confidence/confidence_impl.hpp"

namespace rotavg {

const char* to_string(ConfidenceKind kind) {
  return kind == ConfidenceKind::bootstrap ? "bootstrap" : "asymptotic";
}

void validate(const ConfidenceOptions& options) {
  if (!(options.level > 0 && options.level < 1))
    throw std::invalid_argument("the confidence level must be between 0 and 1 (exclusive)");
  if (options.kind == ConfidenceKind::bootstrap && options.replicates < 1)
    throw std::invalid_argument("the bootstrap needs at least 1 replicate");
}

ConfidenceOutcome confidence_region(std::string_view id, const RotationSet& set,
                                    const Quat& estimate, const ConfidenceOptions& options,
                                    const SolverOptions& solver) {
  validate(options);
  if (!find_method(id)) throw std::invalid_argument("unknown method '" + std::string(id) + "'");
  double farthest = 0;  // samples of positive weight, from the estimate
  for (std::size_t i = 0; i < set.size(); ++i)
    if (set.weight(i) > 0)
      farthest = std::max(farthest, geodesic_distance(estimate, set.rotations[i]));
  if (!(farthest > 1e-12))
    return {std::nullopt,
            "the samples are one rotation: there is no spread to estimate an error from"};
  return options.kind == ConfidenceKind::bootstrap
             ? detail::bootstrap_region(id, set, estimate, options, solver)
             : detail::asymptotic_region(id, set, estimate, options);
}

void add_confidence(std::vector<MethodResult>& results, const RotationSet& set,
                    const ConfidenceOptions& options, const SolverOptions& solver) {
  validate(options);
  for (MethodResult& r : results) {
    if (r.status == Status::failed) continue;
    if (r.axis_only) {  // an axis fit: no rotation to bound
      r.message += (r.message.empty() ? "" : "; ") +
                   std::string("no confidence region: an axis, not a rotation");
      continue;
    }
    ConfidenceOutcome outcome = confidence_region(r.id, set, r.rotation, options, solver);
    r.confidence = outcome.region;
    if (!outcome.region)
      r.message += (r.message.empty() ? "" : "; ") + ("no confidence region: " + outcome.reason);
  }
}

}  // namespace rotavg
