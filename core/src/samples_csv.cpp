#include "rotavg/core/samples_csv.hpp"

#include <cstdio>
#include <sstream>

#include "rotavg/core/angles.hpp"

namespace rotavg {
namespace {

// A CSV field (RFC 4180): quoted when it holds a comma, a quote or a line break.
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string number(double x) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

}  // namespace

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
      out << number(set.times[i]);
    else if (i < set.labels.size())
      out << csv_field(set.labels[i]);
    for (const std::vector<double>& r : residuals)
      out << ',' << (r.empty() ? std::string() : number(to_degrees(r[i])));
    if (flags)
      out << ',' << number(flags->score[i]) << ',' << int(flags->flagged[i]) << '\n';
    else
      out << ",,\n";
  }
  return out.str();
}

}  // namespace rotavg
