// Whether a set of rotations has a meaningful mean at all. Every method
// returns a rotation for any set, but for rotations spread over all of SO(3)
// that rotation is an accident of the sample: its methods say so.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "methods/moments.hpp"

namespace rotavg::detail {

// Eigenvalues of the quaternion scatter K = sum w_i q_i q_i^T / sum w_i (trace
// 1), largest first. Every mean here is a function of the samples near the top
// eigenvector of K (eu-svd is exactly that eigenvector: Markley et al. 2007).
struct Spread {
  double eigenvalues[4] = {1, 0, 0, 0};
  double relative_gap = 1;  // (l1 - l2) / l1: 1 for identical samples, 0 when undefined
  double bingham = 0;       // Bingham's uniformity statistic, 12 n (tr K^2 - 1/4)
  double effective_count = 1;
  std::size_t weighted_count = 0;  // samples of positive weight; 0 for an unweighted set
};

// The documented thresholds (README, "What rotavg warns about").
constexpr double kUndefinedGap = 1e-9;        // l1 == l2 up to rounding: no unique mean
constexpr double kNearlyUndefinedGap = 0.15;  // uniform sets of 1000 stay below 0.12
constexpr double kBinghamMinCount = 10;       // below it the chi^2 law is a poor guide
constexpr double kBinghamChi2_99 = 21.666;    // 99% point of chi^2 with 9 degrees of freedom
// Weights so skewed that a tenth of the samples carry the mean: said, since the
// result then rests on few samples whatever n is.
constexpr double kSkewedWeightsFraction = 0.1;

Spread quaternion_spread(const QuatMoments& m);
// Empty for a set with a well-defined mean; otherwise one sentence saying why not.
std::vector<std::string> spread_warnings(const Spread& s);

}  // namespace rotavg::detail
