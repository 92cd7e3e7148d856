// Internal pieces of the confidence regions: tangent-space Jacobians,
// quantiles, the ellipsoid of a covariance, and the two kinds of region.
#pragma once

#include <string_view>

#include "rotavg/core/confidence.hpp"

namespace rotavg::detail {

// log(exp(-d) exp(v)) = v - Jl^-1(v) d + O(d^2) (BCH; Barfoot, "State Estimation
// for Robotics", 2017, Eq. 7.77 with the inverse left Jacobian of SO(3)).
Mat3 left_jacobian_inverse(const Vec3& v);

// Quantiles: chi-square with 3 and 2 degrees of freedom, standard normal.
double chi_square3_quantile(double p);
double chi_square2_quantile(double p);
double normal_quantile(double p);
// The p-quantile of Hotelling's T^2 in `dim` dimensions from n samples: the
// finite-sample radius^2 of a mean's region; chi-square with `dim` dof as n grows.
double hotelling_quantile(double p, int dim, double n);
// The same, and chi-square with 3 dof, at an upper tail probability (1e-12 and less):
// from the survival function, not from 1 - tail.
double hotelling_upper_quantile(double tail, int dim, double n);
double chi_square3_upper_quantile(double tail);

// Effective number of samples (sum w)^2 / sum w^2 (Kish 1965).
double effective_sample_count(const RotationSet& set);

// Fills semi_axes and directions of {e : e^T C^-1 e <= radius2}, largest first.
void fill_ellipsoid(const Mat3& covariance, double radius2, Confidence& region);

// Axis cone and angle interval of a normal error of covariance C at `estimate`
// (delta method through the rotation vector of the estimate), calibrated by
// Hotelling's T^2 for region.effective_n samples.
void fill_axis_and_angle(const Mat3& covariance, const Quat& estimate, Confidence& region);

ConfidenceOutcome asymptotic_region(std::string_view id, const RotationSet& set,
                                    const Quat& estimate, const ConfidenceOptions& options);
ConfidenceOutcome bootstrap_region(std::string_view id, const RotationSet& set,
                                   const Quat& estimate, const ConfidenceOptions& options,
                                   const SolverOptions& solver);

}  // namespace rotavg::detail
