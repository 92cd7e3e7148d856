// The JSON document of `rotavg average --json`, shared by the CLI and the GUI's
// Export Results so both write the same thing.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rotavg/core/confidence.hpp"
#include "rotavg/core/io/read_rotations.hpp"
#include "rotavg/core/methods.hpp"
#include "rotavg/core/outliers.hpp"

namespace rotavg {

struct InputSummary {
  std::string path;
  std::string format;
  std::size_t count = 0;
  bool weighted = false;
  std::string weights_column;     // the column the weights came from; empty: unweighted
  std::size_t selected = 0;       // the samples averaged (selection.hpp): `count` unless chosen
  std::string selection = "all";  // the choice as given ("--rows 0:10 --positive ..."), or "all"
};
// The summary of what was read (path, format, count, weights), all of it selected.
InputSummary input_summary(const io::ReadResult& input);

// {"input": {...}, "methods": [{"id", "status", "message", "warnings", "angle_rad", "axis",
// "rotvec", "quat_wxyz", "matrix", "confidence", "iterations", "time_ms", "residual_deg"}]}
// and, when `dispersion` is given, "dispersion": {"about", "std_deg", "axes"} (or null).
// A failed method has null rotation fields: no number is dressed as a result.
// An axis-only result (hinge-axis) has "axis" and null rotation fields
// ("angle_rad", "angle_deg", "rotvec", "quat_wxyz", "matrix"); when hinge-axis
// is among `results`, every method has "angle_to_hinge_axis_deg" (the angle
// between the lines of its axis and the hinge axis, or null).
nlohmann::json results_to_json(const InputSummary& input, const std::vector<MethodResult>& results,
                               const SetDispersion* dispersion = nullptr);
nlohmann::json method_result_to_json(const MethodResult& result);
// null, or {"level", "kind", "replicates", "seed" (null when asymptotic), "effective_n",
// "covariance_deg2" [[3],[3],[3]], "semi_axes_deg" [3], "directions" (one unit vector per
// semi-axis), "axis_cone_deg", "angle_interval_deg" [2]}.
nlohmann::json confidence_to_json(const std::optional<Confidence>& confidence);
// null, or {"method", "level", "flagged" (sample numbers, 1-based), "count", "threshold"
// (on the score residual / sigma), "scale_deg" (sigma)}.
nlohmann::json outliers_to_json(const std::optional<OutlierFlags>& flags);

}  // namespace rotavg
