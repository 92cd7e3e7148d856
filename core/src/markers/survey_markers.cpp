// A capture's labels grouped by subject, each marker's gaps and the points
// that are model outputs (issue 25), with the rigid clusters found in it.
#include <algorithm>
#include <set>

#include "rotavg/core/markers_survey.hpp"

namespace rotavg {
namespace {

std::string subject_of(const std::string& label) {
  const std::size_t colon = label.rfind(':');
  return colon == std::string::npos ? "" : label.substr(0, colon);
}

std::string bare(const std::string& label) {
  const std::size_t colon = label.rfind(':');
  return colon == std::string::npos ? label : label.substr(colon + 1);
}

}  // namespace

std::vector<bool> model_outputs(const MarkerTrajectories& data) {
  std::vector<bool> out(data.markers(), false);
  for (std::size_t i = 0; i < data.markers() && i < data.model_output.size(); ++i)
    out[i] = data.model_output[i] != 0;
  // Plug-in Gait's segment axes: origin, anterior, lateral and proximal points
  // of one segment, XXXO/XXXA/XXXL/XXXP (PELO, PELA, PELL, PELP), all four present.
  std::set<std::string> labels(data.labels.begin(), data.labels.end());
  for (std::size_t i = 0; i < data.markers(); ++i) {
    const std::string b = bare(data.labels[i]);
    if (b.size() != 4 || std::string("OALP").find(b[3]) == std::string::npos) continue;
    const std::string stem = data.labels[i].substr(0, data.labels[i].size() - 1);
    bool all = true;
    for (char c : std::string("OALP")) all = all && labels.count(stem + c) > 0;
    if (all) out[i] = true;
  }
  // A point that never moves (the same coordinates in every frame that sees
  // it): a constant stored as a point (Vicon's Mass, Ht, FP1_Assign).
  for (std::size_t k = 0; k < data.markers(); ++k) {
    std::size_t seen = 0;
    bool same = true;
    const Vec3* first = nullptr;
    for (std::size_t f = 0; f < data.frames && same; ++f) {
      if (!data.seen(f, k)) continue;
      ++seen;
      if (first == nullptr) first = &data.at(f, k);
      same = data.at(f, k) == *first;
    }
    if (same && seen >= 2) out[k] = true;
  }
  return out;
}

MarkerSurvey survey_markers(const MarkerTrajectories& data, const ClusterSearch& search) {
  MarkerSurvey s;
  s.search = search;
  const std::vector<bool> model = model_outputs(data);
  for (std::size_t k = 0; k < data.markers(); ++k) {
    MarkerEntry e;
    e.index = k;
    e.label = data.labels[k];
    e.subject = subject_of(e.label);
    std::size_t seen = 0;
    for (std::size_t f = 0; f < data.frames; ++f) seen += data.seen(f, k) ? 1 : 0;
    e.gap_fraction =
        data.frames ? 1.0 - static_cast<double>(seen) / static_cast<double>(data.frames) : 1.0;
    e.model_output = model[k];
    s.model_outputs += e.model_output ? 1 : 0;
    s.markers.push_back(std::move(e));
  }
  s.clusters = find_rigid_clusters(data, search);
  return s;
}

}  // namespace rotavg
