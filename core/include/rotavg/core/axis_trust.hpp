// No axis without a rotation (issue 29): an average whose angle cannot be told from 0 keeps
// its rotation, but its axis means nothing (qaa's 0.0000 deg about a noise direction).
#pragma once

#include <string>
#include <vector>

#include "rotavg/core/methods.hpp"

namespace rotavg {

struct AxisTrust {
  bool defined = true;
  double angle = 0;       // radians, of the average
  double half_width = 0;  // radians: of its 95% interval (or the region's level)
};

// Whether the angle of `result` is distinguishable from 0. With a confidence region (the one
// asked for, else the method's asymptotic 95% region): its angle interval does not reach 0.
// Without one (no formula, too few samples),
// the documented floor: the identity lies outside the 95% region of a mean of `set`,
// phi^T (S / n)^-1 phi > T^2(0.95; 3, n) (Hotelling 1931), with phi the average's rotation
// vector, S the samples' covariance about it (directions under 1/1000 of the largest
// deviation raised to it) and n the effective count. Axis-only and failed results: defined.
AxisTrust axis_trust(const MethodResult& result, const RotationSet& set);

// "the average is the identity within its 95% interval (0.0065° ± 0.4°): its axis is
// undefined; use hinge-axis for the axis of a swing".
std::string undefined_axis_caveat(const AxisTrust& trust);

// Sets axis_undefined and adds the caveat (to warnings and message) of every result whose
// axis is undefined.
void mark_undefined_axes(std::vector<MethodResult>& results, const RotationSet& set);

}  // namespace rotavg
