#include "io/markers/read_marker_set.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "rotavg/core/io/read_markers.hpp"
#include "rotavg/core/markers.hpp"
#include "rotavg/core/markers_rigidity.hpp"

namespace rotavg::io::detail {
namespace {

constexpr double kRmsFloorMm = 1e-6;  // a set of exact fits weighs as 1 nm RMS

// Inverse variance of each frame's fit, 1 / max(rms, floor)^2, the floor the
// median RMS: a fit closer than the typical one is a lucky draw of a few
// markers' noise, not a better frame, and the reference frame of --reference
// first fits itself exactly (RMS 0) without earning any weight by it.
std::vector<double> fit_weights(const std::vector<double>& rms_mm) {
  std::vector<double> sorted = rms_mm;
  const auto mid = sorted.begin() + std::ptrdiff_t(sorted.size() / 2);
  std::nth_element(sorted.begin(), mid, sorted.end());
  const double floor = sorted.empty() ? kRmsFloorMm : std::max(*mid, kRmsFloorMm);
  std::vector<double> weights;
  weights.reserve(rms_mm.size());
  for (double rms : rms_mm) {
    const double e = std::max(rms, floor);
    weights.push_back(1.0 / (e * e));
  }
  return weights;
}

// The fit of one cluster, refused when it is not rigid unless allowed; then
// its caveat joins `nonrigid`, as does too short a capture's (few_frames). `rigidity` keeps the
// largest ratio seen.
MarkerFit checked_fit(const MarkerTrajectories& data, const MarkerFitOptions& fit_options,
                      const ReadOptions& options, const std::string& name, const std::string& which,
                      std::vector<std::string>& nonrigid, double& rigidity) {
  MarkerFit fit;
  try {
    fit = fit_markers(data, fit_options);
  } catch (const std::invalid_argument& e) {
    throw InputError(name, 0, 0, which + e.what());
  }
  const Rigidity check = check_rigidity(data, fit);
  rigidity = std::max(rigidity, check.ratio);
  if (check.few_frames()) nonrigid.push_back(which + check.few_frames_caveat());
  if (check.rigid()) return fit;
  if (!options.allow_nonrigid)
    throw InputError(name, 0, 0,
                     which + std::to_string(fit.markers.size()) +
                         " markers are not one rigid body: " + check.describe() +
                         ". Choose a cluster with --markers (rotavg markers FILE --list shows "
                         "the rigid clusters found), or --allow-nonrigid");
  nonrigid.push_back(which + "not a rigid cluster (--allow-nonrigid): " + check.describe());
  return fit;
}

const char* format_name(MarkerFormat f) {
  switch (f) {
    case MarkerFormat::c3d:
      return "markers-c3d";
    case MarkerFormat::trc:
      return "markers-trc";
    default:
      return "markers-csv";
  }
}

}  // namespace

ReadResult read_marker_set(const Input& input, FileKind kind, const std::string& name,
                           const ReadOptions& options, const Monitor* monitor) {
  std::string scratch;
  const MarkerFormat format = kind == FileKind::c3d   ? MarkerFormat::c3d
                              : kind == FileKind::trc ? MarkerFormat::trc
                                                      : MarkerFormat::csv;
  if (monitor != nullptr) monitor->check();
  const std::string& w = options.weights_column;
  if (!w.empty() && w != "none" && w != "fit")
    throw InputError(name, 0, 0,
                     "--weights " + w +
                         ": a marker file's weights are 'fit' (1 / RMS^2 of each "
                         "frame's rigid fit) or none");
  if (options.reference != "mean" && options.reference != "first")
    throw InputError(name, 0, 0, "--marker-reference " + options.reference + ": mean or first");

  const std::string_view bytes = input.peek(0, input.size(), scratch);
  const MarkerTrajectories data = parse_markers(bytes, name, format);
  if (monitor != nullptr) monitor->check();
  MarkerFitOptions fit_options;
  fit_options.markers = options.markers;
  fit_options.reference =
      options.reference == "first" ? ReferenceShape::first : ReferenceShape::mean;
  std::vector<std::string> nonrigid;
  double rigidity = 0.0;
  MarkerFit fit = checked_fit(data, fit_options, options, name, "", nonrigid, rigidity);
  std::vector<std::string> parent;
  if (!options.relative_to.empty()) {  // the joint: this cluster in the parent's frame
    MarkerFitOptions parent_options = fit_options;
    parent_options.markers = options.relative_to;
    const MarkerFit p =
        checked_fit(data, parent_options, options, name, "--relative-to: ", nonrigid, rigidity);
    try {
      fit = relative_fit(p, fit, fit_options.reference, data.frames);
    } catch (const std::invalid_argument& e) {
      throw InputError(name, 0, 0, e.what());
    }
    parent = p.markers;
  }
  if (monitor != nullptr) monitor->check();

  ReadResult r;
  r.warnings = data.warnings;
  r.format = format_name(format);
  r.set = std::move(fit.set);
  if (w == "fit") {
    r.weights_column = "fit";
    r.set.weights = fit_weights(fit.rms_mm);
  }
  if (fit.dropped > 0) {
    r.warnings.push_back(
        name + ": " + std::to_string(fit.dropped) + " of " + std::to_string(data.frames) +
        (parent.empty() ? " frames dropped (fewer than 3 seen, non-collinear markers)"
                        : " frames dropped (not fitted in both clusters: fewer "
                          "than 3 seen, non-collinear markers in either)"));
  }
  if (options.format != "auto")
    r.warnings.push_back(name + ": --format " + options.format + " has no effect on a marker file");
  if (options.time_column != "none") {  // the frame times, in seconds
    r.set.times = fit.time;
    r.time_column = "frame times";
    r.time_unit = "s";
  }
  if (!options.time_column.empty() && options.time_column != "none")
    r.warnings.push_back(name + ": --time-column " + options.time_column +
                         " has no effect on a marker file (its frame times are the times)");
  ReadResult::MarkerSummary summary;
  summary.markers = std::move(fit.markers);
  summary.frames = data.frames;
  summary.dropped = fit.dropped;
  summary.rms_mm = std::move(fit.rms_mm);
  summary.time = std::move(fit.time);
  summary.reference_first = fit_options.reference == ReferenceShape::first;
  summary.parent = std::move(parent);
  summary.rigidity = rigidity;
  for (const std::string& c : nonrigid) {
    summary.nonrigid += (summary.nonrigid.empty() ? "" : "; ") + c;
    r.warnings.push_back(name + ": " + c);
  }
  r.markers = std::move(summary);
  return r;
}

}  // namespace rotavg::io::detail
