// The confidence region of one average and the options that ask for it
// (issue 11). Held by MethodResult; computed by confidence.hpp.
#pragma once

#include <cstdint>

#include "rotavg/core/rotation.hpp"

namespace rotavg {

enum class ConfidenceKind { asymptotic, bootstrap };
const char* to_string(ConfidenceKind kind);

struct ConfidenceOptions {
  double level = 0.95;  // in (0, 1)
  ConfidenceKind kind = ConfidenceKind::asymptotic;
  int replicates = 1000;   // bootstrap only, >= 1
  std::uint64_t seed = 1;  // bootstrap only: the same seed gives the same bits
};

// The error e of the estimate in the tangent space at it: truth = estimate * exp(e)
// (body frame, as the methods' residuals). All angles in radians.
struct Confidence {
  double level = 0.95;
  ConfidenceKind kind = ConfidenceKind::asymptotic;
  int replicates = 0;              // bootstrap replicates used (0: asymptotic)
  std::uint64_t seed = 0;          // bootstrap seed (0: asymptotic)
  double effective_n = 0;          // (sum w)^2 / sum w^2
  Mat3 covariance = Mat3::Zero();  // of e, rad^2
  // The region {e : e^T C^-1 e <= r^2}: semi-axes sqrt(r^2 lambda_k), largest first,
  // along the columns of `directions`.
  Vec3 semi_axes = Vec3::Zero();
  Mat3 directions = Mat3::Identity();
  double axis_cone = 0;  // half-angle of the cone of the axis direction; pi: undetermined
  double angle_low = 0, angle_high = 0;  // interval of the rotation angle
};

}  // namespace rotavg
