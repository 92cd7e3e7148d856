#include "rotavg/core/results_csv.hpp"

#include <cstdio>

#include "rotavg/core/angles.hpp"
#include "rotavg/core/io/output_file.hpp"
#include "rotavg/core/results_json.hpp"
#include "rotavg/core/rotation.hpp"
#include "rotavg/core/text.hpp"

namespace rotavg {

namespace {}  // namespace

std::string results_csv_text(const std::vector<MethodResult>& results) {
  std::string out =
      "id,status,message,angle_rad,angle_deg,axis_x,axis_y,axis_z,rotvec_x,rotvec_y,rotvec_z,"
      "quat_w,quat_x,quat_y,quat_z,iterations,time_ms,residual_rms_deg,residual_median_deg,"
      "residual_max_deg\n";
  for (const MethodResult& m : results) {
    out += m.id + "," + to_string(m.status) + "," + csv_field(m.message);
    if (m.status == Status::failed) {
      // No number dressed as a result (as in the JSON).
      out +=
          ",,,,,,,,,,,,," + std::to_string(m.iterations) + "," + exact_number(m.time_ms) + ",,,\n";
      continue;
    }
    if (m.axis_only) {  // an axis, no rotation: the angle, rotvec and quat fields are empty
      const Vec3& a = *m.axis_only;
      out += ",,," + exact_number(a.x()) + "," + exact_number(a.y()) + "," + exact_number(a.z()) +
             ",,,,,,,,";
      out += std::to_string(m.iterations) + "," + exact_number(m.time_ms);
      for (double x : {m.residual.rms, m.residual.median, m.residual.max})
        out += "," + exact_number(x * kDegPerRad);
      out += "\n";
      continue;
    }
    const AxisAngle aa = axis_angle_from_quat(m.rotation);
    const Vec3 v = rotvec_from_quat(m.rotation);
    const Quat q = canonical(m.rotation);
    for (double x : {aa.angle, aa.angle * kDegPerRad, aa.axis.x(), aa.axis.y(), aa.axis.z(), v.x(),
                     v.y(), v.z(), q.w(), q.x(), q.y(), q.z()}) {
      out += "," + exact_number(x);
    }
    out += "," + std::to_string(m.iterations) + "," + exact_number(m.time_ms);
    for (double x : {m.residual.rms, m.residual.median, m.residual.max})
      out += "," + exact_number(x * kDegPerRad);
    out += "\n";
  }
  return out;
}

void write_results_file(const std::string& path, const io::ReadResult& input,
                        const std::vector<MethodResult>& results) {
  write_results_file(path, input_summary(input), results);
}

void write_results_file(const std::string& path, const InputSummary& input,
                        const std::vector<MethodResult>& results, const SetDispersion* dispersion,
                        const std::optional<OutlierFlags>* outliers) {
  std::string text;
  if (io::file_extension(path) == "csv") {
    text = results_csv_text(results);
  } else {
    nlohmann::json doc = results_to_json(input, results, dispersion);
    if (outliers) doc["outliers"] = outliers_to_json(*outliers);
    text = doc.dump(2) + "\n";
  }
  io::write_output_file(path, text);
}

}  // namespace rotavg
