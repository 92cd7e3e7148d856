// The cases where the geodesic L1 median is known exactly, which an
// iteration can only approach: a median at a sample (Weiszfeld converges to
// such a vertex slowly), and samples on one geodesic whose weight splits in
// half, where the median is a whole arc and an iteration stops anywhere on it.
#pragma once

#include <optional>
#include <string>

#include "methods/method_impl.hpp"

namespace rotavg::detail {

// Sample k is the median iff |sum_{i != k} w_i u_i| <= w_k at it, with u_i the
// unit tangent towards sample i (the subgradient condition; Vardi & Zhang
// 2000). Returns the sample nearest `estimate` if it is within kNearSample
// times `mean_distance` (the mean distance to the samples) and passes.
constexpr double kNearSample = 1e-4;
std::optional<Quat> median_at_nearest_sample(const RotationSet& set, const Quat& estimate,
                                             double mean_distance);

struct MedianArc {
  Quat midpoint;        // the answer given: the arc's midpoint
  double length = 0.0;  // radians
  std::string caveat;   // says the median is not unique
};
// For samples on one geodesic (spanning less than pi) whose weights split
// exactly in half at a gap, every rotation on that gap's arc is a median.
std::optional<MedianArc> median_arc(const RotationSet& set);

}  // namespace rotavg::detail
