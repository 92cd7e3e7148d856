#include "methods/spread.hpp"

#include <Eigen/Eigenvalues>
#include <cstdio>

namespace rotavg::detail {

Spread quaternion_spread(const QuatMoments& m) {
  Spread s;
  const Eigen::Matrix4d k = m.scatter();
  const Eigen::Vector4d l = Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d>(k).eigenvalues();
  for (int i = 0; i < 4; ++i) s.eigenvalues[i] = l(3 - i);
  s.relative_gap = (s.eigenvalues[0] - s.eigenvalues[1]) / s.eigenvalues[0];
  s.effective_count = m.effective_count();
  // Bingham (1974): under uniformity on S^3, (p (p + 2) / 2) n (tr K^2 - 1/p)
  // with p = 4 is asymptotically chi^2 with (p - 1)(p + 2) / 2 = 9 dof.
  s.bingham = 12.0 * s.effective_count * (k.squaredNorm() - 0.25);
  return s;
}

std::vector<std::string> spread_warnings(const Spread& s) {
  std::vector<std::string> out;
  char text[400];
  if (s.relative_gap < kUndefinedGap) {
    std::snprintf(text, sizeof text,
                  "the mean is undefined: the two largest eigenvalues of the quaternion scatter "
                  "sum w q q^T / sum w are equal (%.6g, %.6g), so no rotation is closer to the "
                  "samples than every other",
                  s.eigenvalues[0], s.eigenvalues[1]);
    out.emplace_back(text);
  } else if (s.relative_gap < kNearlyUndefinedGap) {
    std::snprintf(text, sizeof text,
                  "the mean is nearly undefined: the samples spread over much of SO(3) (the two "
                  "largest eigenvalues of the quaternion scatter are %.4f and %.4f, relative gap "
                  "%.3f < %.2f)",
                  s.eigenvalues[0], s.eigenvalues[1], s.relative_gap, kNearlyUndefinedGap);
    out.emplace_back(text);
  }
  if (s.effective_count >= kBinghamMinCount && s.bingham < kBinghamChi2_99) {
    std::snprintf(text, sizeof text,
                  "the samples cannot be told apart from rotations uniform over SO(3): Bingham's "
                  "test statistic %.1f is below %.1f, the 99%% point of chi^2(9)",
                  s.bingham, kBinghamChi2_99);
    out.emplace_back(text);
  }
  if (s.weighted_count >= 2 &&
      s.effective_count < kSkewedWeightsFraction * double(s.weighted_count)) {
    std::snprintf(text, sizeof text,
                  "the weights are concentrated on few samples: the effective sample size "
                  "(sum w)^2 / sum w^2 is %.3g of %zu weighted samples, so the mean rests on "
                  "about that many",
                  s.effective_count, s.weighted_count);
    out.emplace_back(text);
  }
  return out;
}

}  // namespace rotavg::detail
