// The table of `rotavg average`: one row per method, then the messages.
#include "cli/results_table.hpp"

#include <cstdio>

#include "cli/vector_text.hpp"
#include "rotavg/core/angles.hpp"

namespace rotavg::cli {
namespace {

// The angle of each method's axis to the hinge axis, when hinge-axis was asked for.
std::string hinge_column(const std::vector<MethodResult>& results, const MethodResult& r) {
  if (!find_result(results, "hinge-axis")) return "";
  const std::optional<double> a = angle_to_hinge_axis(results, r);
  char text[32];
  if (a) {
    std::snprintf(text, sizeof text, " %9.5f", to_degrees(*a));
  } else {
    std::snprintf(text, sizeof text, " %9s", "-");
  }
  return text;
}

}  // namespace

void print_results_table(const std::vector<MethodResult>& results) {
  const bool hinge = find_result(results, "hinge-axis") != nullptr;
  const int w = hinge ? 10 : 7;  // the id column: "hinge-axis" is 10 wide
  std::printf("%-*s %-13s %10s %10s  %-29s %9s %9s %5s %9s%s\n", w, "method", "status", "angle/rad",
              "angle/deg", "axis", "rms/deg", "max/deg", "iter", "time/ms",
              hinge ? " hinge/deg" : "");
  const double deg = 180.0 / kPi;
  for (const MethodResult& r : results) {
    const std::string to_hinge = hinge_column(results, r);
    if (r.status == Status::failed) {
      std::printf("%-*s %-13s %10s %10s  %-29s %9s %9s %5d %9.3f%s\n", w, r.id.c_str(),
                  to_string(r.status), "-", "-", "-", "-", "-", r.iterations, r.time_ms,
                  to_hinge.c_str());
      continue;
    }
    const std::string status =
        std::string(to_string(r.status)) + (r.warnings.empty() ? "" : "*");  // * a caveat below
    if (r.axis_only) {  // an axis, no angle ("—" is one column wide, three bytes)
      std::printf("%-*s %-13s %12s %12s  %-29s %9.5f %9.5f %5d %9.3f%s\n", w, r.id.c_str(),
                  status.c_str(), "—", "—", vector_text(*r.axis_only).c_str(), r.residual.rms * deg,
                  r.residual.max * deg, r.iterations, r.time_ms, to_hinge.c_str());
      continue;
    }
    const AxisAngle aa = axis_angle_from_quat(r.rotation);
    std::printf("%-*s %-13s %10.6f %10.5f  %-29s %9.5f %9.5f %5d %9.3f%s\n", w, r.id.c_str(),
                status.c_str(), aa.angle, aa.angle * deg,
                r.axis_undefined ? "—                          " : vector_text(aa.axis).c_str(),
                r.residual.rms * deg, r.residual.max * deg, r.iterations, r.time_ms,
                to_hinge.c_str());
  }
  bool header = false;
  for (const MethodResult& r : results) {
    if (r.message.empty()) continue;
    if (!header) std::printf("\n");
    header = true;
    std::printf("%s: %s\n", r.id.c_str(), r.message.c_str());
  }
  for (const MethodResult& r : results) {
    if (r.warnings.empty()) continue;
    std::printf("\n*: the result comes with a caveat, in its message above\n");
    break;
  }
}

}  // namespace rotavg::cli
