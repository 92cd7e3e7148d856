// OpenSim's TRC marker files: "PathFileType" line, a line of keys (DataRate,
// CameraRate, NumFrames, NumMarkers, Units, ...) and one of their values, the
// marker names (each over three columns), "X1 Y1 Z1 ...", then rows of
// Frame#, Time and X, Y, Z per marker, tab-separated; empty cells are gaps.
#include <map>

#include "io/markers/marker_text.hpp"
#include "rotavg/core/io/read_markers.hpp"

namespace rotavg::io {
namespace {

using detail::Field;
using detail::TextLine;

TextLine need_line(detail::LineCursor& lines, const std::string& file, const char* what) {
  std::optional<TextLine> l = lines.next();
  if (!l) throw InputError(file, 0, 0, std::string("the file ends before ") + what);
  return *l;
}

}  // namespace

MarkerTrajectories parse_trc(std::string_view text, const std::string& name) {
  detail::LineCursor lines(text);
  const TextLine first = need_line(lines, name, "the PathFileType line");
  if (first.text.substr(0, 12) != "PathFileType")
    throw InputError(name, 1, 1, "a TRC file starts with PathFileType");
  const TextLine keys = need_line(lines, name, "the line of keys (DataRate, ...)");
  const TextLine values = need_line(lines, name, "the line of DataRate, NumMarkers, ... values");
  // Keys and values split at runs of tabs and spaces: writers pad them
  // (Rajagopal's "  100.0\t\t  100.0") and end them with tabs.
  const std::vector<Field> key_fields = detail::split_fields(keys.text, ' ');
  const std::vector<Field> value_fields = detail::split_fields(values.text, ' ');
  std::map<std::string, Field> header;
  for (std::size_t i = 0; i < key_fields.size() && i < value_fields.size(); ++i)
    header[lower_ascii(key_fields[i].text)] = value_fields[i];
  const auto value = [&](const char* key) -> const Field& {
    const auto it = header.find(key);
    if (it == header.end())
      throw InputError(name, keys.number, 0, std::string("the header has no ") + key + " value");
    return it->second;
  };
  const double markers_d =
      detail::number_field(value("nummarkers"), name, values.number, "NumMarkers");
  const double frames_d =
      detail::number_field(value("numframes"), name, values.number, "NumFrames");
  if (markers_d < 0 || markers_d > 1e6 || markers_d != static_cast<long>(markers_d))
    throw InputError(name, values.number, value("nummarkers").column, "NumMarkers is not a count");
  MarkerTrajectories out;
  out.rate_hz = detail::number_field(value("datarate"), name, values.number, "DataRate");
  out.units = std::string(value("units").text);
  const double to_mm = millimetres_per_unit(out.units);
  if (to_mm == 0.0)
    throw InputError(name, values.number, value("units").column,
                     "unknown Units '" + out.units + "' (mm, cm, m, in, ft)");
  const auto markers = static_cast<std::size_t>(markers_d);

  const TextLine names = need_line(lines, name, "the line of marker names");
  const std::vector<Field> name_fields = detail::split_fields(names.text, '\t');
  for (std::size_t i = 2; i < name_fields.size(); ++i)
    if (!name_fields[i].text.empty()) out.labels.emplace_back(name_fields[i].text);
  if (out.labels.size() != markers)
    throw InputError(name, names.number, 0,
                     std::to_string(out.labels.size()) + " marker names, NumMarkers says " +
                         std::to_string(markers));
  need_line(lines, name, "the X1 Y1 Z1 line");

  const char sep = '\t';
  while (std::optional<TextLine> l = lines.next()) {
    if (l->text.find_first_not_of(" \t") == std::string_view::npos) continue;  // blank
    std::vector<Field> f =
        detail::split_fields(l->text, l->text.find('\t') == std::string_view::npos ? ' ' : sep);
    while (f.size() > 2 + 3 * markers && f.back().text.empty()) f.pop_back();  // trailing tabs
    if (f.size() < 2 || f.size() > 2 + 3 * markers)
      throw InputError(name, l->number, 0,
                       std::to_string(f.size()) + " fields, a row has Frame#, Time and " +
                           std::to_string(3 * markers) + " coordinates");
    out.time.push_back(detail::number_field(f[1], name, l->number, "Time"));
    for (std::size_t k = 0; k < markers; ++k) {
      std::optional<double> c[3];
      for (std::size_t j = 0; j < 3; ++j) {
        const std::size_t at = 2 + 3 * k + j;
        if (at < f.size()) c[j] = detail::gap_or_number(f[at], name, l->number);
      }
      const bool seen = c[0] && c[1] && c[2];
      out.visible.push_back(seen ? 1 : 0);
      out.positions.push_back(seen ? Vec3(Vec3(*c[0], *c[1], *c[2]) * to_mm) : Vec3(Vec3::Zero()));
    }
    ++out.frames;
  }
  if (frames_d != static_cast<double>(out.frames))
    out.warnings.push_back(name + ":" + std::to_string(values.number) + ":" +
                           std::to_string(value("numframes").column) + ": NumFrames says " +
                           std::string(value("numframes").text) + ", the file has " +
                           std::to_string(out.frames) + " rows; the rows are read");
  return out;
}

}  // namespace rotavg::io
