#include "cli/samples_output.hpp"

#include <cstdio>
#include <sstream>

#include "rotavg/core/angles.hpp"
#include "rotavg/core/text.hpp"

namespace rotavg::cli {
namespace {}  // namespace

std::string samples_csv(const RotationSet& set, const std::vector<MethodResult>& results,
                        const std::optional<OutlierFlags>& flags) {
  std::ostringstream out;
  const bool timed = !set.times.empty();
  out << "sample," << (timed ? "time" : "label");
  std::vector<std::vector<double>> residuals;
  for (const MethodResult& r : results) {
    out << ",residual_deg_" << r.id;
    residuals.push_back(r.status == Status::failed ? std::vector<double>{}
                                                   : residual_angles(set, r.rotation));
  }
  out << ",outlier_score,outlier\n";
  for (std::size_t i = 0; i < set.size(); ++i) {
    out << i + 1 << ',';
    if (timed)
      out << exact_number(set.times[i]);
    else if (i < set.labels.size())
      out << csv_field(set.labels[i]);
    for (const std::vector<double>& r : residuals)
      out << ',' << (r.empty() ? std::string() : exact_number(to_degrees(r[i])));
    if (flags)
      out << ',' << exact_number(flags->score[i]) << ',' << int(flags->flagged[i]) << '\n';
    else
      out << ",,\n";
  }
  return out.str();
}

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
