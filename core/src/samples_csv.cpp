#include "rotavg/core/samples_csv.hpp"

#include <sstream>

#include "rotavg/core/angles.hpp"
#include "rotavg/core/text.hpp"

namespace rotavg {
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

}  // namespace rotavg
