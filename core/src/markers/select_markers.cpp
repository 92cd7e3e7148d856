// Choosing the marker cluster by name (--markers M1,M2,...) and the unit of
// a file's coordinates.
#include <algorithm>
#include <cctype>
#include <stdexcept>

#include "rotavg/core/markers.hpp"
#include "rotavg/core/text.hpp"

namespace rotavg {
namespace {

std::string trim(const std::string& s) {
  const std::size_t b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t") - b + 1);
}

std::string known_names(const MarkerTrajectories& data) {
  std::string all;
  for (std::size_t i = 0; i < data.markers() && i < 20; ++i)
    all += (i ? ", " : "") + data.labels[i];
  if (data.markers() > 20) all += ", ...";
  return all;
}

// Every marker whose label matches `name` in the first way that matches any.
std::vector<std::size_t> matches(const MarkerTrajectories& data, const std::string& name) {
  std::vector<std::size_t> found;
  for (std::size_t i = 0; i < data.markers(); ++i)
    if (data.labels[i] == name) found.push_back(i);
  if (!found.empty()) return found;
  for (std::size_t i = 0; i < data.markers(); ++i)
    if (lower_ascii(data.labels[i]) == lower_ascii(name))
      found.push_back(i);
  if (!found.empty()) return found;
  const std::string suffix = ":" + lower_ascii(name);  // C3D's "Subject:Marker" labels
  for (std::size_t i = 0; i < data.markers(); ++i) {
    const std::string l = lower_ascii(data.labels[i]);
    if (l.size() > suffix.size() && l.compare(l.size() - suffix.size(), suffix.size(), suffix) == 0)
      found.push_back(i);
  }
  return found;
}

}  // namespace

double millimetres_per_unit(const std::string& unit) {
  const std::string u = lower_ascii(trim(unit));
  if (u == "mm" || u == "millimeters" || u == "millimetres") return 1.0;
  if (u == "cm" || u == "centimeters" || u == "centimetres") return 10.0;
  if (u == "m" || u == "meters" || u == "metres") return 1000.0;
  if (u == "in" || u == "inch" || u == "inches") return 25.4;
  if (u == "ft" || u == "feet") return 304.8;
  return 0.0;
}

std::vector<std::size_t> select_markers(const MarkerTrajectories& data, const std::string& list) {
  std::vector<std::size_t> chosen;
  if (trim(list).empty()) {
    for (std::size_t i = 0; i < data.markers(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        if (lower_ascii(data.labels[i]) == lower_ascii(data.labels[j]))
          throw std::invalid_argument("two markers are called '" + data.labels[i] + "' (points " +
                                      std::to_string(j + 1) + " and " + std::to_string(i + 1) +
                                      "): name the cluster with --markers (see --list)");
      }
      chosen.push_back(i);
    }
  } else {
    std::size_t start = 0;
    while (start <= list.size()) {
      const std::size_t comma = std::min(list.find(',', start), list.size());
      const std::string name = trim(list.substr(start, comma - start));
      start = comma + 1;
      if (name.empty())
        throw std::invalid_argument("--markers: an empty marker name in '" + list + "'");
      const std::vector<std::size_t> found = matches(data, name);
      if (found.empty())
        throw std::invalid_argument("--markers: no marker '" + name + "' (the file has " +
                                    known_names(data) + ")");
      if (found.size() > 1) {
        std::string which, points;
        for (std::size_t i : found) {
          which += (which.empty() ? "" : ", ") + data.labels[i];
          points += (points.empty() ? "" : " and ") + std::to_string(i + 1);
        }
        throw std::invalid_argument("--markers: '" + name + "' is ambiguous (" + which +
                                    "; points " + points + ")");
      }
      if (std::find(chosen.begin(), chosen.end(), found[0]) != chosen.end())
        throw std::invalid_argument("--markers: '" + name + "' is named twice");
      chosen.push_back(found[0]);
    }
  }
  if (chosen.size() < 3)
    throw std::invalid_argument("a rigid fit needs at least 3 markers, the cluster has " +
                                std::to_string(chosen.size()));
  return chosen;
}

}  // namespace rotavg
