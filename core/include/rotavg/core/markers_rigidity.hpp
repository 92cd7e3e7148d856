// Whether a fitted marker cluster is a rigid body at all (issue 25): each
// frame's fit RMS relative to the cluster's RMS radius. A fit whose residual
// is a large fraction of the cluster's size is not the rotation of anything
// (a whole body fitted as one, markers of two segments).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "rotavg/core/markers.hpp"

namespace rotavg {

// The median over frames of fit RMS / RMS radius (or of its robust form,
// Rigidity::median_ratio) above which a cluster is refused. Measured on
// ../shared/data/capture, its README's real clusters: thigh and shank plates
// 0.45-1.1%, the box 0.07%, pelvis markers 0.8-3.0% (skin moves); whole
// bodies 15% (c3d.org's Eb015, 26 markers) and 53% (the jogging file).
constexpr double kRigidityBound = 0.05;

struct Rigidity {
  double rms_radius_mm = 0.0;  // of the reference shape: sqrt(mean |p_k - centroid|^2)
  double median_rms_mm = 0.0;  // of the frames' fits
  double rms_ratio = 0.0;      // median_rms_mm / rms_radius_mm
  // The same by medians, which a few far points (a "Mag" point 200 m away)
  // cannot hide: per frame the median marker residual over the median marker
  // distance from the seen markers' coordinate-wise median, the median over
  // frames.
  double median_ratio = 0.0;
  double ratio = 0.0;  // the larger of the two, checked against kRigidityBound
  // The markers whose distance to another marker of the cluster varies most
  // (largest standard deviation over the frames that see both), worst first:
  // label and that spread in mm; at most 5.
  std::vector<std::pair<std::string, double>> worst;
  bool rigid() const { return ratio <= kRigidityBound; }
  // "the fit's median RMS 540 mm is 80% of the cluster's RMS radius 676 mm
  // (at most 5%): not a rigid body; the markers moving most against the others:
  // LFIN (310 mm), ..."
  std::string describe() const;
};

// The rigidity of `fit`'s cluster in `data`.
Rigidity check_rigidity(const MarkerTrajectories& data, const MarkerFit& fit);

}  // namespace rotavg
