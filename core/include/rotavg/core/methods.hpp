// The averaging methods of Sharf, Wolf & Rubin (2010) and beyond, behind one
// entry point. Method ids are fixed: the CLI, the GUI and the tests use them.
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rotavg/core/confidence_region.hpp"
#include "rotavg/core/rotation_set.hpp"

namespace rotavg {

enum class Status { ok, failed, not_converged };
const char* to_string(Status s);

struct Residuals {      // geodesic angle from the result to each sample, radians
  double rms = 0.0;     // weighted
  double median = 0.0;  // weighted median
  double max = 0.0;     // over samples with non-zero weight
};

struct MethodResult {
  std::string id;
  Status status = Status::failed;
  // The reason when not ok; when ok, notes (e.g. certification) followed by
  // the caveats of `warnings`, joined by "; ".
  std::string message;
  // Caveats on a result that is not failed: the mean is ambiguous, not
  // certified as the global minimum, or the set has no meaningful mean.
  std::vector<std::string> warnings;
  Quat rotation = Quat::Identity();  // unused (identity) for an axis-only result
  // Set for an axis-only result (hinge-axis, MethodInfo::axis_only) that is
  // not failed: the unit axis. Such a result has no rotation or angle.
  std::optional<Vec3> axis_only;
  // The angle cannot be told from 0 (axis_trust.hpp): the rotation stands, its axis is
  // noise, left out of the JSON, the tables and the figures.
  bool axis_undefined = false;
  int iterations = 0;
  double time_ms = 0.0;  // the algorithm proper, without residuals
  Residuals residual;
  // The region of the error of `rotation`, when asked (confidence.hpp) and available.
  std::optional<Confidence> confidence;
};

struct MethodInfo {
  std::string id;        // e.g. "ri-rv"
  std::string name;      // e.g. "Riemannian mean, rotation-vector equations"
  std::string equation;  // e.g. "Eq. 14-18"
  std::string summary;   // one line: what it computes and when to trust it
  // An axis fit (hinge-axis), not an average rotation: asked for by name, not part of "all".
  bool axis_only = false;
};

// All methods in their fixed display order.
const std::vector<MethodInfo>& method_catalog();
const MethodInfo* find_method(std::string_view id);
// Parses "all" (every method that averages rotations; axis fits such as
// hinge-axis are asked for by name, "all,hinge-axis") or a comma list of ids; throws
// std::invalid_argument naming an unknown id.
std::vector<std::string> parse_method_list(std::string_view list);

struct SolverOptions {
  int max_iterations = 100;
  double tolerance = 1e-13;  // stop when the step or the mean gradient is below this, radians
  bool residuals = true;     // fill MethodResult::residual (one more pass over the data)
  // Set from another thread to stop the iterative methods: status failed, "cancelled".
  const std::atomic<bool>* cancel = nullptr;
  // A start near the answer (the bootstrap's: the full-sample estimate). ri-l1
  // solves from it first, and from its usual starts only when that answer is not
  // certified global; ri-trim starts its inlier alternation there instead of
  // searching every sample for the tightest core. ri-m and ri-rv start from rva,
  // which is nearer a mean.
  std::optional<Quat> start;
};

// Throws std::invalid_argument for an empty set or bad weights (negative,
// non-finite, all zero, wrong count). Never throws for numerical failure:
// that is reported in the result's status.
MethodResult average(std::string_view id, const RotationSet& set,
                     const SolverOptions& options = {});
// Every method of `ids`, sharing the work they have in common (moments,
// spread check, starts). `on_result`, if given, is called after each method
// with its result (for progress); `options.cancel` stops the iterative ones.
std::vector<MethodResult> average_all(
    const std::vector<std::string>& ids, const RotationSet& set, const SolverOptions& options = {},
    const std::function<void(const MethodResult&)>& on_result = nullptr);

// The result of method `id` in `results`, or nullptr.
const MethodResult* find_result(const std::vector<MethodResult>& results, std::string_view id);

// The unit axis of a result that is not failed: the axis of an axis-only
// result, else its rotation's axis; nullopt when failed or the angle is 0.
std::optional<Vec3> result_axis(const MethodResult& result);
// Angle between the lines through the origin along two unit vectors, [0, pi/2] radians.
double line_angle(const Vec3& a, const Vec3& b);
// The angle from the axis of `result` to the hinge-axis result among
// `results`, radians; nullopt when either has no axis.
std::optional<double> angle_to_hinge_axis(const std::vector<MethodResult>& results,
                                          const MethodResult& result);

// For each sample, the angle between the unit `axis` a and R_i a (how far the
// sample moves the axis), radians: the hinge-axis residual.
std::vector<double> axis_residual_angles(const RotationSet& set, const Vec3& axis);
double axis_residual_angle(const Quat& sample, const Vec3& axis);

// Geodesic angle from `mean` to every sample, radians.
std::vector<double> residual_angles(const RotationSet& set, const Quat& mean);
Residuals summarize_residuals(const RotationSet& set, std::vector<double> angles);

}  // namespace rotavg
