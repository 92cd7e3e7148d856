// Outlier flags with a family-wise level: a clean set (a Gaussian cloud in the tangent space,
// of any shape) has any flag at all with probability about alpha, whatever its size.
// Each sample's residual is its rotation vector in the tangent space at a robust mean; its
// score is the Mahalanobis distance to the inliers' mean against their robust covariance (a
// reweighted, truncation-corrected estimate in the manner of the reweighted MCD, Rousseeuw &
// Van Driessen, Technometrics 1999). A sample is flagged when its squared score exceeds the
// Sidak level alpha_n = 1 - (1 - alpha)^(1/n) of a new observation's law against a covariance
// estimated from m inliers: (m + 1)/m * 3 (m - 1)/(m - 3) F(3, m - 3) (Hotelling's T^2 of a
// prediction; chi^2_3 for m > kChiSquareInliers), m the inliers' count times a small-sample
// factor (kReweightEfficiency, outliers.cpp). So a swing's ends are not outliers; a
// sample off the swing's line is.
#pragma once

#include <string>
#include <vector>

#include "rotavg/core/methods.hpp"

namespace rotavg {

// A direction whose robust standard deviation is below this fraction of the largest one is
// given this fraction (a pure swing or hinge: nearly all variance in one direction). A sample
// off such a set's line by more than threshold * kDegenerateRatio * the largest deviation is
// flagged; rounding noise of the data never is.
constexpr double kDegenerateRatio = 1e-3;
// Above this many inliers the F law is replaced by its limit, chi^2_3.
constexpr double kChiSquareInliers = 5000;

struct OutlierFlags {
  std::string method;  // the id of the robust mean the residuals are to
  Quat center = Quat::Identity();
  double level = 0.01;             // alpha: of the whole set (family-wise)
  double sample_level = 0.01;      // alpha_n: each sample's (Sidak)
  double scale = 0;                // sigma, radians: isotropic robust scale (the start)
  Vec3 std_dev = Vec3::Zero();     // the robust covariance's standard deviations, largest first
  Mat3 axes = Mat3::Identity();    // their directions (columns)
  Mat3 covariance = Mat3::Zero();  // radians^2, in the tangent space at `center`
  Vec3 offset = Vec3::Zero();      // the inliers' mean in that tangent space
  double inliers = 0;              // m: the (weighted, effective) count the covariance rests on
  bool degenerate = false;         // some direction was raised to kDegenerateRatio
  double threshold = 0;            // on the score (Mahalanobis distance)
  std::vector<double> score;       // Mahalanobis distance, per sample
  std::vector<char> flagged;       // score > threshold
  std::size_t count = 0;           // flagged samples
};

// Flags about `center` (e.g. ri-trim's result). The start is the isotropic robust scale
// sigma (from the 10%-quantile of the residual angles up to the scale consistent with the
// inliers within 4.03 sigma); its inliers give the first covariance, then the samples not
// flagged until the inlier set repeats (from the MCD's half-coverage concentration steps
// when that leaves under half of the weight), then the samples within chi^2_3(0.975), the
// reweighted MCD's cut, until that set repeats: the flags hold up to half of the samples as
// outliers, as the MCD. Throws std::invalid_argument for a level outside
// (0, 1), an empty set or bad weights.
OutlierFlags flag_outliers(const RotationSet& set, const Quat& center, double level,
                           std::string method = "ri-trim");
// The same about ri-trim's mean: the result in `results` when it holds one,
// else computed here. Throws std::runtime_error "ri-trim failed: WHY" when it fails.
OutlierFlags flag_outliers(const RotationSet& set, double level, const SolverOptions& options = {},
                           const std::vector<MethodResult>& results = {});

// The flags of a subset (rows `index` of a set of n samples) as flags of the whole set: the
// samples left out are not flagged and have a NaN score.
OutlierFlags flags_of_whole_set(const OutlierFlags& subset, const std::vector<std::size_t>& index,
                                std::size_t n);

}  // namespace rotavg
