// Whether a fitted marker cluster is a rigid body at all (issue 25): each
// frame's fit RMS relative to the cluster's RMS radius. A fit whose residual
// is a large fraction of the cluster's size is not the rotation of anything
// (a whole body fitted as one, markers of two segments).
#pragma once

#include <cstddef>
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
// A cluster is also refused when a pair of its markers changes its distance
// (standard deviation over the frames that see both) by more than
// max(kPairSpreadMm, kPairSpreadFraction x the pair's mean distance): three
// markers across a joint pass the ratio above (sideCutting R.TH1,R.TH2,R.SH1:
// 4.7%) but not this. Measured on ../shared/data/capture: every real cluster
// named in its README and every cluster `--list` finds keeps each pair within
// 5.4 mm (skin-mounted pelvis markers; plates 0.6-2.9 mm, the box 0.4 mm);
// thigh-to-shank triples of sideCutting, walking2, Rajagopal, subject01 and
// jogging vary by 10-42 mm. Markers near the joint's axis hardly move apart
// (Eb015's LTH3,LSK1,LSK2: 5.8 mm, as much as a skin pelvis): no distance
// bound tells those from skin motion.
constexpr double kPairSpreadMm = 8.0;
constexpr double kPairSpreadFraction = 0.02;
// Fewer frames than this are too little evidence: a whole body that hardly
// moves looks rigid over so short a capture, so every result says so.
constexpr std::size_t kRigidityMinFrames = 30;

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
  // The pair whose distance varies most against its bound (spread / bound,
  // the bound max(kPairSpreadMm, kPairSpreadFraction x mean distance)).
  double pair_spread_mm = 0.0;
  double pair_distance_mm = 0.0;  // that pair's mean distance
  double pair_excess = 0.0;       // its spread / its bound: above 1 is refused
  std::string pair;               // "A-B"
  std::size_t frames = 0;         // the frames fitted: the evidence
  bool rigid() const { return ratio <= kRigidityBound && pair_excess <= 1.0; }
  bool few_frames() const { return frames < kRigidityMinFrames; }
  // "rigidity seen over only 29 frames (fewer than 30): ..." (few_frames()).
  std::string few_frames_caveat() const;
  // "the fit's median RMS 540 mm is 80% of the cluster's RMS radius 676 mm
  // (at most 5%): not a rigid body; the markers moving most against the others:
  // LFIN (310 mm), ..."
  std::string describe() const;
};

// The rigidity of `fit`'s cluster in `data`.
Rigidity check_rigidity(const MarkerTrajectories& data, const MarkerFit& fit);

}  // namespace rotavg
