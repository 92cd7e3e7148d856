// Marker trajectories (frames x markers, as in C3D, TRC and CSV captures) and
// their per-frame rigid fit to a reference shape: the rotation of the marker
// cluster in each frame, as the paper's test case 4 obtained its rotations
// (Sharf, Wolf & Rubin 2010, Section 4.5).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "rotavg/core/rotation_set.hpp"

namespace rotavg {

struct MarkerTrajectories {
  std::vector<std::string> labels;  // one name per marker
  std::size_t frames = 0;
  std::vector<Vec3> positions;        // frames x markers, frame-major, millimetres
  std::vector<std::uint8_t> visible;  // frames x markers: 1 seen, 0 a gap
  std::vector<double> time;           // seconds, one per frame
  double rate_hz = 0.0;               // 0: unknown
  std::string units = "mm";           // the file's own units, before the conversion to mm
  // Per marker: 1 for a point a model computed, not a marker (C3D labels listed
  // under POINT:ANGLES, FORCES, MOMENTS, POWERS); empty: none known.
  std::vector<std::uint8_t> model_output;
  // What the reader read in spite of the file ("FILE: ..."), for the caller to show.
  std::vector<std::string> warnings;

  std::size_t markers() const { return labels.size(); }
  const Vec3& at(std::size_t frame, std::size_t marker) const {
    return positions[frame * labels.size() + marker];
  }
  bool seen(std::size_t frame, std::size_t marker) const {
    return visible[frame * labels.size() + marker] != 0;
  }
};

// Millimetres per unit for "mm", "cm", "m", "in", "ft" (any case); 0 when unknown.
double millimetres_per_unit(const std::string& unit);

// The markers named in `list` ("M1,M2,..."; empty: all), in that order.
// Names match exactly, else case-insensitively, else as the unique marker
// whose label ends in ":NAME" (C3D subject prefixes). Throws
// std::invalid_argument naming an unknown or ambiguous name, a repeated one,
// or a cluster of fewer than three markers, or two markers of one name when
// all are asked for.
std::vector<std::size_t> select_markers(const MarkerTrajectories& data, const std::string& list);

enum class ReferenceShape {
  mean,   // the mean shape in the mean pose, by generalised Procrustes analysis (Gower 1975)
  first,  // the first frame in which every marker of the cluster is seen, in its pose
};

struct MarkerFitOptions {
  std::string markers;  // as select_markers takes it
  ReferenceShape reference = ReferenceShape::mean;
  int max_iterations = 50;     // generalised Procrustes rounds at most
  double tolerance_mm = 1e-9;  // stop when no reference marker moves more
};

struct MarkerFit {
  RotationSet set;                        // one rotation per kept frame, labels = time in s
  std::vector<double> time;               // s, per kept frame
  std::vector<double> rms_mm;             // the fit's RMS residual per kept frame, mm
  std::vector<std::size_t> frame;         // 0-based index of each kept frame in the file
  std::vector<std::string> markers;       // the cluster's labels
  std::vector<std::size_t> marker_index;  // and their indices in the file
  std::vector<Vec3> reference;            // the reference shape, mm, centred, in its pose
  std::size_t dropped = 0;                // frames with fewer than 3 seen, non-collinear markers
  int iterations = 0;                     // Procrustes rounds used (0 for ReferenceShape::first)
};

// The rotation R of each frame with y_k ~ R p_k + t over the seen markers k
// (Kabsch 1976 / Horn 1987 with det R = +1; gaps weigh 0), p the reference
// shape. The mean shape is put in the frames' mean pose, so its rotations
// average (chordal L2) to the identity: they are relative to the capture's
// mean pose, which no single frame's noise tilts. With the first complete
// frame as reference they are relative to that frame's pose. Throws
// std::invalid_argument when no frame sees the whole cluster (or no frame can
// be fitted).
MarkerFit fit_markers(const MarkerTrajectories& data, const MarkerFitOptions& options = {});

// A joint's rotations (issue 25): per frame seen by both fits, the child
// cluster's rotation in the parent cluster's frame, R_p^T R_c (the knee as
// thigh -> shank), expressed relative to the joint's reference pose as a single
// cluster's rotations are: its chordal L2 mean (the normalised sum of the
// quaternions, Section 3.1) when `reference` is mean, its first frame when
// first. A hinge about a fixed axis a of the parent then gives rotations about
// a in the parent's reference frame, which hinge-axis recovers. The result
// keeps the child's markers and reference; rms_mm is sqrt(rms_c^2 + rms_p^2).
MarkerFit relative_fit(const MarkerFit& parent, const MarkerFit& child, ReferenceShape reference,
                       std::size_t frames);

// One frame: the proper rotation and RMS residual fitting the seen points
// `measured` (seen[k] != 0) to `reference` (both n points). Returns false
// when fewer than 3 are seen or they are (nearly) collinear.
bool fit_frame(const Vec3* reference, const Vec3* measured, const std::uint8_t* seen, std::size_t n,
               Quat& rotation, double& rms);

}  // namespace rotavg
