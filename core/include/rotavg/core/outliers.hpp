// Per-sample outlier flags: a sample is discordant at level alpha when its residual
// to a robust mean exceeds sigma * sqrt(chi^2_3 quantile(1 - alpha)), with sigma the
// robust inlier scale. Under an isotropic Gaussian tangent model e ~ N(0, sigma^2 I)
// the residual angle is |e| = sigma * chi_3, so a clean sample is flagged with
// probability alpha (a robust distance test in the manner of Rousseeuw & van Zomeren,
// JASA 1990, with the 3-dof chi law of the rotation's tangent space).
#pragma once

#include <string>
#include <vector>

#include "rotavg/core/methods.hpp"

namespace rotavg {

struct OutlierFlags {
  std::string method;  // the id of the robust mean the residuals are to
  Quat center = Quat::Identity();
  double level = 0.01;        // alpha
  double scale = 0;           // sigma, radians: robust inlier scale about the centre
  double threshold = 0;       // on the score: sqrt(chi^2_3 quantile(1 - level))
  std::vector<double> score;  // residual / sigma, per sample
  std::vector<char> flagged;  // score > threshold
  std::size_t count = 0;      // flagged samples
};

// Flags about `center` (e.g. ri-trim's result). sigma is estimated from the samples of
// positive weight: from their 10%-quantile up to the scale consistent with the inliers
// within 4.03 sigma (it survives up to 90% of outliers far from the core); at least
// 1e-12 rad. Throws std::invalid_argument for a level outside (0, 1), an empty set
// or bad weights.
OutlierFlags flag_outliers(const RotationSet& set, const Quat& center, double level,
                           std::string method = "ri-trim");
// The same about ri-trim's mean: the result in `results` when it holds one,
// else computed here. Throws std::runtime_error "ri-trim failed: WHY" when it fails.
OutlierFlags flag_outliers(const RotationSet& set, double level, const SolverOptions& options = {},
                           const std::vector<MethodResult>& results = {});

}  // namespace rotavg
