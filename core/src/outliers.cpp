#include "rotavg/core/outliers.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "confidence/confidence_impl.hpp"
#include "methods/robust_scale.hpp"

namespace rotavg {

OutlierFlags flag_outliers(const RotationSet& set, const Quat& center, double level,
                           std::string method) {
  if (!(level > 0 && level < 1))
    throw std::invalid_argument("the outlier level must be between 0 and 1 (exclusive)");
  if (set.rotations.empty()) throw std::invalid_argument("no rotations to flag");
  if (set.weighted() && set.weights.size() != set.size())
    throw std::invalid_argument("the weights do not match the rotations");
  // Weights relative to the largest: their sums cannot overflow.
  std::vector<double> weight(set.size(), 1.0);
  if (set.weighted()) {
    const double largest = *std::max_element(set.weights.begin(), set.weights.end());
    for (double w : set.weights)
      if (!(std::isfinite(w) && w >= 0)) throw std::invalid_argument("bad weight");
    if (!(largest > 0)) throw std::invalid_argument("all weights are zero");
    for (std::size_t i = 0; i < set.size(); ++i) weight[i] = set.weights[i] / largest;
  }
  OutlierFlags out;
  out.method = std::move(method);
  out.center = center;
  out.level = level;
  const std::vector<double> residual = residual_angles(set, center);
  out.scale = detail::robust_scale(residual, weight);
  out.threshold = std::sqrt(detail::chi_square3_quantile(1 - level));
  out.score.resize(set.size());
  out.flagged.resize(set.size());
  for (std::size_t i = 0; i < set.size(); ++i) {
    out.score[i] = residual[i] / out.scale;
    out.flagged[i] = out.score[i] > out.threshold;
    out.count += out.flagged[i];
  }
  return out;
}

OutlierFlags flag_outliers(const RotationSet& set, double level, const SolverOptions& options,
                           const std::vector<MethodResult>& results) {
  if (!(level > 0 && level < 1))
    throw std::invalid_argument("the outlier level must be between 0 and 1 (exclusive)");
  const MethodResult* given = find_result(results, "ri-trim");
  const MethodResult computed = given ? MethodResult{} : average("ri-trim", set, options);
  const MethodResult& robust = given ? *given : computed;
  if (robust.status == Status::failed)
    throw std::runtime_error("ri-trim failed: " + robust.message);
  return flag_outliers(set, robust.rotation, level, "ri-trim");
}

}  // namespace rotavg
