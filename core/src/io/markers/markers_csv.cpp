// CSV of marker columns: optional `#` comment lines (`# units: m` sets the
// unit, mm by default), a header of NAME_x, NAME_y, NAME_z (or NAME:X, ...)
// triples plus a time column (and optionally a frame column), then rows;
// empty cells and NaN are gaps.
#include <optional>

#include "io/markers/marker_columns.hpp"
#include "io/markers/marker_text.hpp"
#include "rotavg/core/io/read_markers.hpp"

namespace rotavg::io {

MarkerTrajectories parse_marker_csv(std::string_view text, const std::string& name) {
  detail::LineCursor lines(text);
  MarkerTrajectories out;
  std::optional<detail::TextLine> head;
  while ((head = lines.next())) {
    const std::string_view t = head->text;
    if (t.find_first_not_of(" \t") == std::string_view::npos) continue;
    if (t[0] != '#') break;
    const std::string low = lower_ascii(t);
    const std::size_t u = low.find("units:");
    if (u != std::string::npos) {
      const std::size_t b = low.find_first_not_of(" \t", u + 6);
      out.units = b == std::string::npos ? "" : std::string(t.substr(b));
      while (!out.units.empty() && (out.units.back() == ' ' || out.units.back() == '\t'))
        out.units.pop_back();
      if (millimetres_per_unit(out.units) == 0.0)
        throw InputError(name, head->number, static_cast<long>(u) + 1,
                         "unknown units '" + out.units + "' (mm, cm, m, in, ft)");
    }
  }
  if (!head) throw InputError(name, 0, 0, "no header line");
  const char sep = detail::marker_csv_separator(head->text);
  const std::vector<detail::Field> fields = detail::split_fields(head->text, sep);
  const std::optional<detail::MarkerColumns> cols = detail::marker_columns(fields);
  if (!cols)
    throw InputError(name, head->number, 0,
                     "the header names no marker columns (NAME_x, NAME_y, NAME_z or NAME:X, ...)");
  out.labels = cols->names;
  const double to_mm = millimetres_per_unit(out.units);
  const std::size_t markers = out.labels.size();
  while (std::optional<detail::TextLine> l = lines.next()) {
    if (l->text.find_first_not_of(" \t") == std::string_view::npos || l->text[0] == '#') continue;
    const std::vector<detail::Field> f = detail::split_fields(l->text, sep);
    if (f.size() != fields.size())
      throw InputError(
          name, l->number, 0,
          std::to_string(f.size()) + " fields, the header has " + std::to_string(fields.size()));
    if (cols->time >= 0)
      out.time.push_back(
          detail::number_field(f[static_cast<std::size_t>(cols->time)], name, l->number, "time"));
    for (std::size_t k = 0; k < markers; ++k) {
      std::optional<double> c[3];
      for (std::size_t j = 0; j < 3; ++j)
        c[j] = detail::gap_or_number(f[cols->first[k] + j], name, l->number);
      const bool seen = c[0] && c[1] && c[2];
      out.visible.push_back(seen ? 1 : 0);
      out.positions.push_back(seen ? Vec3(Vec3(*c[0], *c[1], *c[2]) * to_mm) : Vec3(Vec3::Zero()));
    }
    ++out.frames;
  }
  if (out.frames == 0) throw InputError(name, 0, 0, "empty input (no data rows)");
  if (out.time.size() >= 2 && out.time[1] > out.time[0])
    out.rate_hz = 1.0 / (out.time[1] - out.time[0]);
  if (cols->time < 0) {  // no time column: the frame number
    for (std::size_t i = 0; i < out.frames; ++i) out.time.push_back(static_cast<double>(i));
  }
  return out;
}

}  // namespace rotavg::io
