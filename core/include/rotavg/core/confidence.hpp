// Confidence regions of the averages and the dispersion of a data set
// (issue 11). Asymptotic regions are M-estimator sandwiches in the tangent
// space at the estimate; bootstrap regions resample the samples (with their
// weights) and are the same bits for a given seed on any thread count.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rotavg/core/confidence_region.hpp"
#include "rotavg/core/methods.hpp"

namespace rotavg {

// Throws std::invalid_argument for a level outside (0, 1) or replicates < 1.
void validate(const ConfidenceOptions& options);

struct ConfidenceOutcome {
  std::optional<Confidence> region;
  std::string reason;  // why there is no region
};

// The region of method `id`'s estimate `estimate` on `set` (validated as by average()).
ConfidenceOutcome confidence_region(std::string_view id, const RotationSet& set,
                                    const Quat& estimate, const ConfidenceOptions& options,
                                    const SolverOptions& solver = {});

// Fills `confidence` of every result that is not failed; a region that is not
// available adds "no confidence region: <reason>" to the result's message.
void add_confidence(std::vector<MethodResult>& results, const RotationSet& set,
                    const ConfidenceOptions& options, const SolverOptions& solver = {});

// The spread of the samples themselves: principal axes and standard deviations
// of their weighted log residuals log(mean^-1 q_i) in the tangent space at `mean`.
struct Dispersion {
  Vec3 std_dev = Vec3::Zero();   // radians, largest first
  Mat3 axes = Mat3::Identity();  // columns, in the order of std_dev
};
Dispersion dispersion(const RotationSet& set, const Quat& mean);

// The dispersion about the average of method `about` (empty: no method gave one).
struct SetDispersion {
  std::string about;
  Dispersion value;
};
// About ri-rv's average, else about the first result that is not failed.
SetDispersion set_dispersion(const RotationSet& set, const std::vector<MethodResult>& results);

}  // namespace rotavg
