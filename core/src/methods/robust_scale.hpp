// The scale of inlier residuals under an isotropic Gaussian tangent model, from
// data that may hold a majority of outliers: residual angle = sigma * chi_3.
#pragma once

#include <cstddef>
#include <vector>

namespace rotavg::detail {

// Below this fraction of the weight the inliers cannot be told from a coincidence:
// ri-trim and the outlier flags survive up to 1 - kMinInlierFraction outliers.
constexpr double kMinInlierFraction = 0.1;
// Residuals beyond kInlierCut * sigma are rejected: sqrt of the 99.9% point of chi^2_3.
extern const double kInlierCut;
// A scale below this (radians) is taken as this: samples that coincide to rounding.
constexpr double kScaleFloor = 1e-12;

// Weighted p-quantile of `values` (the smallest v with weight(<= v) >= p * total).
double weighted_quantile(std::vector<std::pair<double, double>> value_weight, double p);

// The kMinInlierFraction-quantile of the residuals that do not coincide with the
// centre (< 1e-15 rad): the radius of the centre's tightest core (the least-quantile idea
// of Rousseeuw 1984). 0 when every residual coincides.
double core_radius(const std::vector<double>& residual, const std::vector<double>& weight);
// A start for sigma: core_radius over the same quantile of chi_3, as if every sample were
// an inlier (an upper value when there are outliers, a start that does not lock onto a
// chance sub-cluster when there are none).
double initial_scale(const std::vector<double>& residual, const std::vector<double>& weight);

// Sigma from the residuals within `cut` (radians) of the centre, corrected for the
// truncation at kInlierCut sigma: E[chi^2_3; chi^2_3 < c^2] = 3 P(chi^2_5 < c^2) (the
// chi-square moment identity), so sigma^2 = sum w r^2 / (3 sum w P5(c^2)/P3(c^2)).
double inlier_scale(const std::vector<double>& residual, const std::vector<double>& weight,
                    double cut);

// Sigma about a fixed centre: from initial_scale, inlier_scale with cut kInlierCut sigma
// until the inlier set repeats (it grows from below to the consistent value; at most
// 100 rounds). Zero-weight samples do not count.
double robust_scale(const std::vector<double>& residual, const std::vector<double>& weight);

// Log-likelihood of a mixture of a Gaussian core (sigma, weight share pi of the inliers
// `in`) and rotations uniform on SO(3): sum w_i log(pi g(r_i) + 1 - pi), with g the
// tangent Gaussian's density relative to the Haar measure,
// (2 pi sigma^2)^(-3/2) exp(-r^2 / 2 sigma^2) 8 pi^2 (r/2)^2 / sin^2(r/2).
double mixture_log_likelihood(const std::vector<double>& residual,
                              const std::vector<double>& weight, const std::vector<char>& in,
                              double sigma);

// P(chi^2_k <= x) for k = 3 and 5 (Abramowitz & Stegun 26.4.4 and its recurrence 26.4.8).
double chi_square3_cdf(double x);
double chi_square5_cdf(double x);

}  // namespace rotavg::detail
