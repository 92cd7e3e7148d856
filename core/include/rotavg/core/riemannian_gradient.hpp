// The paper's gradient of the Riemannian cost in rotation-vector coordinates
// (Eq. 15-16), exposed for tests and for anyone who wants Eq. 18 directly.
#pragma once

#include "rotavg/core/rotation_set.hpp"

namespace rotavg {

// Functions of the estimate phi used by Eq. 16, each finite at |phi| = 0.
struct EstimateTerms {
  double angle, cos_t, sin_t, sinc_t;
  double a1;  // 2 (1 - cos t) / t
  double a3;  // sin t - 2 (1 - cos t) / t
  double a4;  // cos t - sin t / t
  Vec3 axis;  // f = phi / |phi|
};
EstimateTerms estimate_terms(const Vec3& phi);

// g_i of Eq. 16 for one sample (any quaternion sign).
Vec3 g_vector(const EstimateTerms& e, const Quat& sample);

// x / sin x, exact near 0.
double angle_over_sin(double angle);

// Left side of Eq. 18, sum w_i (dphi_i / sin dphi_i) g_i, which equals
// -grad f for f = sum w_i dphi_i^2 (Eq. 14-15). Serial; for tests.
Vec3 eq18_sum(const RotationSet& set, const Vec3& phi);

}  // namespace rotavg
