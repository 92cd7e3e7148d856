#include "cli/samples_output.hpp"

#include <cstdio>

#include "rotavg/core/angles.hpp"

namespace rotavg::cli {

void print_outliers(const std::optional<OutlierFlags>& flags, const std::string& why) {
  if (!flags) {
    std::printf("\nNo outlier flags: %s\n", why.c_str());
    return;
  }
  std::printf(
      "\n%zu sample%s flagged as outlier%s (level %g for the whole set: Mahalanobis distance "
      "in the tangent space at %s > %.4g, robust standard deviations %.4g, %.4g, %.4g deg%s)",
      flags->count, flags->count == 1 ? "" : "s", flags->count == 1 ? "" : "s", flags->level,
      flags->method.c_str(), flags->threshold, to_degrees(flags->std_dev(0)),
      to_degrees(flags->std_dev(1)), to_degrees(flags->std_dev(2)),
      flags->degenerate ? ", degenerate: the small ones raised to 1/1000 of the largest" : "");
  std::size_t shown = 0;
  for (std::size_t i = 0; i < flags->flagged.size() && shown < 10; ++i) {
    if (!flags->flagged[i]) continue;
    std::printf("%s%zu", shown == 0 ? ": samples " : ", ", i + 1);
    ++shown;
  }
  std::printf("%s\n", flags->count > shown ? ", ..." : "");
}

}  // namespace rotavg::cli
