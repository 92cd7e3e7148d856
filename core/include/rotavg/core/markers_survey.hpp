// What a marker capture holds before any fit (issue 25): its labels grouped by
// subject prefix, each marker's gaps, the points that are model outputs, and
// the rigid clusters found in the data, so that a user (`rotavg markers
// --list`, the window's marker chooser) picks a segment instead of fitting a
// whole body as one rigid body.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "rotavg/core/markers.hpp"

namespace rotavg {

struct MarkerEntry {
  std::size_t index = 0;      // in the file
  std::string label;          // as the file writes it
  std::string subject;        // the prefix before the last ':' ("boite"); empty: none
  double gap_fraction = 0.0;  // frames that do not see it / frames
  bool model_output = false;  // computed by a model (never proposed in a cluster)
};

struct RigidCluster {
  std::vector<std::size_t> markers;  // file indices, in file order
  std::vector<std::string> labels;   // their labels
  double rms_radius_mm = 0.0;        // RMS distance of the markers from their centroid
  double spread_mm = 0.0;            // the largest standard deviation of a pairwise distance
  std::size_t frames = 0;            // frames that see every marker of the cluster
  std::string list() const;          // "M1,M2,M3", as --markers takes it
};

struct ClusterSearch {
  // A pair is rigid when the standard deviation of its distance, over the
  // frames that see both, is at most max(spread_mm, spread_fraction x its mean).
  // Measured on ../shared/data/capture: thigh and shank plates vary by 0.5-2.1 mm,
  // head to pelvis markers of a walk by 4.9 mm over 600 mm (0.8%).
  double spread_mm = 2.5;
  double spread_fraction = 0.005;
  double min_common = 0.1;  // a pair must be seen together in this fraction of the frames
  std::size_t min_markers = 3;
};

struct MarkerSurvey {
  std::vector<MarkerEntry> markers;    // file order
  std::vector<RigidCluster> clusters;  // largest first; no marker in two
  std::size_t model_outputs = 0;       // how many markers are model outputs
  ClusterSearch search;                // the tolerance used
};

// Whether marker `i` is a model output: listed under C3D POINT:ANGLES,
// FORCES, MOMENTS or POWERS (data.model_output), or one of a Plug-in Gait
// segment's axis points XXXO, XXXA, XXXL, XXXP (all four present, as
// PELO/PELA/PELL/PELP), or a point that never moves (a constant stored as a
// point, as Vicon's Mass and Ht).
std::vector<bool> model_outputs(const MarkerTrajectories& data);

// The labels, gaps, model outputs and rigid clusters of `data`.
MarkerSurvey survey_markers(const MarkerTrajectories& data, const ClusterSearch& search = {});

// The rigid clusters alone: maximal sets of markers (not model outputs, nor
// of a label another marker shares or --markers cannot name) whose
// every pair is rigid as `search` says and which some frame sees whole;
// greedily the largest (then the tightest) first, each marker in one at most.
std::vector<RigidCluster> find_rigid_clusters(const MarkerTrajectories& data,
                                              const ClusterSearch& search = {});

}  // namespace rotavg
