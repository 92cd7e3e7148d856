#include "rotavg/core/results_json.hpp"

#include <cmath>

#include "rotavg/core/angles.hpp"

namespace rotavg {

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
  } else {
    const AxisAngle aa = axis_angle_from_quat(r.rotation);
    const Vec3 rv = rotvec_from_quat(r.rotation);
    const Mat3 m = matrix_from_quat(r.rotation);
    j["angle_rad"] = aa.angle;
    j["angle_deg"] = aa.angle * 180.0 / kPi;
    j["axis"] = {aa.axis.x(), aa.axis.y(), aa.axis.z()};
    j["rotvec"] = {rv.x(), rv.y(), rv.z()};
    j["quat_wxyz"] = {r.rotation.w(), r.rotation.x(), r.rotation.y(), r.rotation.z()};
    j["matrix"] = json::array();
    for (int i = 0; i < 3; ++i) j["matrix"].push_back({m(i, 0), m(i, 1), m(i, 2)});
    const double deg = 180.0 / kPi;
    j["residual_deg"] = {{"rms", r.residual.rms * deg},
                         {"median", r.residual.median * deg},
                         {"max", r.residual.max * deg}};
  }
  j["iterations"] = r.iterations;
  j["time_ms"] = r.time_ms;
  return j;
}

InputSummary input_summary(const io::ReadResult& input) {
  return {input.path, input.format, input.set.size(), input.set.weighted(), input.weights_column};
}

nlohmann::json results_to_json(const InputSummary& input,
                               const std::vector<MethodResult>& results) {
  nlohmann::json j;
  j["input"] = {{"path", input.path},
                {"format", input.format},
                {"count", input.count},
                {"weighted", input.weighted},
                {"weights_column",
                 input.weighted ? nlohmann::json(input.weights_column) : nlohmann::json(nullptr)}};
  j["methods"] = nlohmann::json::array();
  for (const MethodResult& r : results) j["methods"].push_back(method_result_to_json(r));
  return j;
}

}  // namespace rotavg
