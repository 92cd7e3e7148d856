#include "cli/markers_list.hpp"

#include <cstdio>
#include <map>
#include <sstream>

#include "rotavg/core/markers_rigidity.hpp"
#include "rotavg/core/text.hpp"

namespace rotavg::cli {
std::string markers_list_text(const std::string& path, const MarkerTrajectories& data,
                              const MarkerSurvey& survey) {
  std::ostringstream out;
  out << path << ": " << data.markers() << " points, " << data.frames << " frames";
  if (data.rate_hz > 0.0) out << " at " << fixed(data.rate_hz, data.rate_hz < 10 ? 3 : 0) << " Hz";
  out << ", units " << data.units << '\n';
  // Markers grouped by subject prefix, in file order within each.
  std::map<std::string, std::vector<const MarkerEntry*>> by_subject;
  std::vector<std::string> order;
  for (const MarkerEntry& e : survey.markers) {
    if (e.model_output) continue;
    if (by_subject.find(e.subject) == by_subject.end()) order.push_back(e.subject);
    by_subject[e.subject].push_back(&e);
  }
  for (const std::string& subject : order) {
    const auto& list = by_subject[subject];
    out << (subject.empty() ? "markers" : "subject " + subject + ":") << " (" << list.size()
        << "; gaps: the fraction of frames that do not see it)\n";
    for (const MarkerEntry* e : list) {
      char line[160];
      std::snprintf(line, sizeof line, "  %-24s %5.1f%% gaps\n", e->label.c_str(),
                    100.0 * e->gap_fraction);
      out << line;
    }
  }
  if (survey.model_outputs > 0) {
    out << "model outputs and constants, not markers (" << survey.model_outputs
        << "; never proposed):\n ";
    std::size_t width = 1;
    for (const MarkerEntry& e : survey.markers) {
      if (!e.model_output) continue;
      if (width + e.label.size() + 1 > 96) out << "\n ", width = 1;
      out << ' ' << e.label;
      width += e.label.size() + 1;
    }
    out << '\n';
  }
  const ClusterSearch& s = survey.search;
  out << "rigid clusters found (every pair's distance varies by at most " << fixed(s.spread_mm, 1)
      << " mm or " << fixed(100.0 * s.spread_fraction, 1)
      << "% (standard deviation) over the frames that see both): " << survey.clusters.size()
      << '\n';
  const double seconds = data.rate_hz > 0.0 ? static_cast<double>(data.frames) / data.rate_hz : 0.0;
  if (!survey.clusters.empty() &&
      (data.frames < kRigidityMinFrames || (seconds > 0.0 && seconds < 1.0)))
    out << "  (only " << data.frames << " frames"
        << (seconds > 0.0 ? ", " + fixed(seconds, 2) + " s" : std::string())
        << ": a body that hardly moves looks rigid over so short a capture)\n";
  for (const RigidCluster& c : survey.clusters) {
    out << "  " << c.list() << "\n      " << c.markers.size() << " markers, RMS radius "
        << fixed(c.rms_radius_mm, 1) << " mm, distance spread " << fixed(c.spread_mm, 2)
        << " mm, seen whole in " << c.frames << " of " << data.frames << " frames\n";
  }
  if (!survey.clusters.empty())
    out << "fit one with: rotavg markers " << path << " --markers " << survey.clusters[0].list()
        << '\n';
  return out.str();
}

}  // namespace rotavg::cli
