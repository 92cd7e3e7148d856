#include "rotavg/core/results_json.hpp"

#include <cmath>

#include "rotavg/core/angles.hpp"

namespace rotavg {
namespace {

// [a, b, c] (or more), built in place: an initializer list copies every element.
nlohmann::json numbers(std::initializer_list<double> values) {
  nlohmann::json j = nlohmann::json::array();
  auto& a = j.get_ref<nlohmann::json::array_t&>();
  a.reserve(values.size());
  for (const double v : values) a.emplace_back(v);
  return j;
}

nlohmann::json vec_deg(const Vec3& v) {
  return numbers({to_degrees(v.x()), to_degrees(v.y()), to_degrees(v.z())});
}

// Rows: the columns of `m`, each a unit vector.
nlohmann::json unit_rows(const Mat3& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (int k = 0; k < 3; ++k) rows.push_back(numbers({m(0, k), m(1, k), m(2, k)}));
  return rows;
}

nlohmann::json residuals_deg(const Residuals& r) {
  const double deg = 180.0 / kPi;
  nlohmann::json j = nlohmann::json::object();
  j["rms"] = r.rms * deg;
  j["median"] = r.median * deg;
  j["max"] = r.max * deg;
  return j;
}

}  // namespace

nlohmann::json confidence_to_json(const std::optional<Confidence>& c) {
  using nlohmann::json;
  if (!c) return nullptr;
  const bool boot = c->kind == ConfidenceKind::bootstrap;
  json cov = json::array();
  const double deg2 = kDegPerRad * kDegPerRad;
  for (int i = 0; i < 3; ++i)
    cov.push_back(
        {c->covariance(i, 0) * deg2, c->covariance(i, 1) * deg2, c->covariance(i, 2) * deg2});
  return {{"level", c->level},
          {"kind", to_string(c->kind)},
          {"replicates", boot ? json(c->replicates) : json(nullptr)},
          {"seed", boot ? json(c->seed) : json(nullptr)},
          {"effective_n", c->effective_n},
          {"covariance_deg2", cov},
          {"semi_axes_deg", vec_deg(c->semi_axes)},
          {"directions", unit_rows(c->directions)},
          {"axis_cone_deg", to_degrees(c->axis_cone)},
          {"angle_interval_deg", {to_degrees(c->angle_low), to_degrees(c->angle_high)}}};
}

nlohmann::json outliers_to_json(const std::optional<OutlierFlags>& f) {
  if (!f) return nullptr;
  nlohmann::json flagged = nlohmann::json::array();
  for (std::size_t i = 0; i < f->flagged.size(); ++i)
    if (f->flagged[i]) flagged.push_back(i + 1);
  return {{"method", f->method},
          {"level", f->level},
          {"sample_level", f->sample_level},
          {"flagged", flagged},
          {"count", f->count},
          {"threshold", f->threshold},
          {"scale_deg", to_degrees(f->scale)},
          {"std_deg", vec_deg(f->std_dev)},
          {"axes", unit_rows(f->axes)},
          {"inliers", f->inliers},
          {"degenerate", f->degenerate}};
}

nlohmann::json dispersion_to_json(const std::string& about, const Dispersion& d) {
  nlohmann::json j = nlohmann::json::object();  // assigned, not a list of pairs: fewer copies
  j["about"] = about;
  j["std_deg"] = vec_deg(d.std_dev);
  j["axes"] = unit_rows(d.axes);
  return j;
}

nlohmann::json method_result_to_json(const MethodResult& r) {
  using nlohmann::json;
  json j;
  j["id"] = r.id;
  const MethodInfo* info = find_method(r.id);
  j["name"] = info ? info->name : "";
  j["equation"] = info ? info->equation : "";
  j["status"] = to_string(r.status);
  j["message"] = r.message;
  j["warnings"] = r.warnings;
  if (r.status == Status::failed) {
    for (const char* k : {"angle_rad", "axis", "rotvec", "quat_wxyz", "matrix", "residual_deg"}) {
      j[k] = nullptr;
    }
  } else if (r.axis_only) {
    // An axis, no rotation: the rotation fields are null, not an identity.
    for (const char* k : {"angle_rad", "angle_deg", "rotvec", "quat_wxyz", "matrix"})
      j[k] = nullptr;
    const Vec3& a = *r.axis_only;
    j["axis"] = numbers({a.x(), a.y(), a.z()});
    j["residual_deg"] = residuals_deg(r.residual);
  } else {
    const AxisAngle aa = axis_angle_from_quat(r.rotation);
    const Vec3 rv = rotvec_from_quat(r.rotation);
    const Mat3 m = matrix_from_quat(r.rotation);
    j["angle_rad"] = aa.angle;
    j["angle_deg"] = aa.angle * 180.0 / kPi;
    // No axis without a rotation: null when the angle cannot be told from 0.
    j["axis"] = r.axis_undefined ? json(nullptr) : numbers({aa.axis.x(), aa.axis.y(), aa.axis.z()});
    j["rotvec"] = numbers({rv.x(), rv.y(), rv.z()});
    j["quat_wxyz"] = numbers({r.rotation.w(), r.rotation.x(), r.rotation.y(), r.rotation.z()});
    j["matrix"] = unit_rows(m.transpose());  // the rows of m
    j["residual_deg"] = residuals_deg(r.residual);
  }
  j["confidence"] = confidence_to_json(r.confidence);
  j["iterations"] = r.iterations;
  j["time_ms"] = r.time_ms;
  return j;
}

InputSummary input_summary(const io::ReadResult& input) {
  return {
      input.path,       input.format, input.set.size(), input.set.weighted(), input.weights_column,
      input.set.size(), "all"};
}

nlohmann::json results_to_json(const InputSummary& input, const std::vector<MethodResult>& results,
                               const SetDispersion* dispersion) {
  nlohmann::json j;
  nlohmann::json& in = j["input"];
  in["path"] = input.path;
  in["format"] = input.format;
  in["count"] = input.count;
  in["weighted"] = input.weighted;
  in["weights_column"] =
      input.weighted ? nlohmann::json(input.weights_column) : nlohmann::json(nullptr);
  in["selected"] = input.selected;
  in["selection"] = input.selection;
  j["methods"] = nlohmann::json::array();
  const bool hinge = find_result(results, "hinge-axis") != nullptr;
  for (const MethodResult& r : results) {
    nlohmann::json m = method_result_to_json(r);
    if (hinge) {  // the angle between the lines of the two axes, null where either has none
      const std::optional<double> a = angle_to_hinge_axis(results, r);
      m["angle_to_hinge_axis_deg"] = a ? nlohmann::json(to_degrees(*a)) : nlohmann::json(nullptr);
    }
    j["methods"].push_back(std::move(m));
  }
  if (dispersion)
    j["dispersion"] = dispersion->about.empty()
                          ? nlohmann::json(nullptr)
                          : dispersion_to_json(dispersion->about, dispersion->value);
  return j;
}

}  // namespace rotavg
