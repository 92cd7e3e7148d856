// The residual of one sample to any result, for the views that show one
// sample at a time (the data table, the status line).
#pragma once

#include "rotavg/core/methods.hpp"

namespace rotavg {

// To a result that is not failed: the geodesic angle, or for an axis-only
// result (hinge-axis) the angle by which the sample moves the axis.
double sample_residual(const MethodResult& result, const Quat& sample);

}  // namespace rotavg
