#include "cli/confidence_output.hpp"

#include <cstdio>
#include <string>

#include "cli/vector_text.hpp"
#include "rotavg/core/angles.hpp"

namespace rotavg::cli {

void print_confidence(const std::vector<MethodResult>& results, const ConfidenceOptions& options) {
  std::printf("\nConfidence regions, %g%% %s", 100 * options.level, to_string(options.kind));
  if (options.kind == ConfidenceKind::bootstrap)
    std::printf(" (%d replicates, seed %llu)", options.replicates,
                static_cast<unsigned long long>(options.seed));
  std::printf(": the error of each average in the tangent space at it, degrees\n");
  std::printf("%-7s %-29s %13s  %s\n", "method", "semi-axes/deg", "axis cone/deg",
              "angle interval/deg");
  for (const MethodResult& r : results) {
    if (!r.confidence) {
      std::printf("%-7s %s\n", r.id.c_str(),
                  r.status == Status::failed ? "-" : "none (why: in its message above)");
      continue;
    }
    const Confidence& c = *r.confidence;
    char axes[64];
    std::snprintf(axes, sizeof axes, "%9.5f %9.5f %9.5f", to_degrees(c.semi_axes(0)),
                  to_degrees(c.semi_axes(1)), to_degrees(c.semi_axes(2)));
    std::printf("%-7s %-29s %13.5f  [%.5f, %.5f]\n", r.id.c_str(), axes, to_degrees(c.axis_cone),
                to_degrees(c.angle_low), to_degrees(c.angle_high));
  }
  std::printf(
      "(axis cone 180: the region holds the identity, so no axis is excluded; the "
      "semi-axes' directions and the covariance are in --json)\n");
}

void print_dispersion(const SetDispersion& d) {
  if (d.about.empty()) return;
  std::printf("\nDispersion of the samples about %s: standard deviations %.5f, %.5f, %.5f deg\n",
              d.about.c_str(), to_degrees(d.value.std_dev(0)), to_degrees(d.value.std_dev(1)),
              to_degrees(d.value.std_dev(2)));
  std::printf("  along %s, %s, %s\n", vector_text(d.value.axes.col(0)).c_str(),
              vector_text(d.value.axes.col(1)).c_str(), vector_text(d.value.axes.col(2)).c_str());
}

}  // namespace rotavg::cli
