// Which marker format a file holds, and reading one whole.
#include "rotavg/core/io/read_markers.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "io/markers/marker_columns.hpp"
#include "io/markers/marker_text.hpp"
#include "rotavg/core/io/output_file.hpp"

namespace rotavg::io {

MarkerFormat detect_marker_format(const std::string& path, std::string_view start) {
  const auto* b = reinterpret_cast<const unsigned char*>(start.data());
  // C3D: byte 2 is the key 0x50, byte 1 the parameter section's block, whose
  // byte 4 is the processor type 84-86 (c3d.org, "The header section").
  if (start.size() >= 2 && b[1] == 0x50 && b[0] >= 2) {
    if (file_extension(path) == "c3d") return MarkerFormat::c3d;
    const std::size_t proc = (static_cast<std::size_t>(b[0]) - 1) * 512 + 3;
    if (start.size() >= 512 && proc < start.size() && b[proc] >= 84 && b[proc] <= 86)
      return MarkerFormat::c3d;
  }
  const std::string_view text = start.substr(0, 3) == "\xEF\xBB\xBF" ? start.substr(3) : start;
  if (text.substr(0, 12) == "PathFileType") return MarkerFormat::trc;
  // Marker CSV: the first line that is neither blank nor a comment is a header
  // of marker triples.
  detail::LineCursor lines(text);
  while (std::optional<detail::TextLine> l = lines.next()) {
    const std::string_view t = l->text;
    if (t.find_first_not_of(" \t") == std::string_view::npos || t[0] == '#') continue;
    if (t.size() > 64 * 1024) return MarkerFormat::none;
    const auto fields = detail::split_fields(t, detail::marker_csv_separator(t));
    return detail::marker_columns(fields) ? MarkerFormat::csv : MarkerFormat::none;
  }
  return MarkerFormat::none;
}

MarkerTrajectories parse_markers(std::string_view bytes, const std::string& name,
                                 MarkerFormat format) {
  switch (format) {
    case MarkerFormat::c3d:
      return parse_c3d(bytes, name);
    case MarkerFormat::trc:
      return parse_trc(bytes, name);
    case MarkerFormat::csv:
      return parse_marker_csv(bytes, name);
    default:
      throw InputError(name, 0, 0, "not a marker file (C3D, TRC or CSV of marker columns)");
  }
}

MarkerTrajectories read_markers(const std::string& path) {
  std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::fopen(path.c_str(), "rb"), &std::fclose);
  if (!f) throw InputError(path, 0, 0, std::string("cannot open: ") + std::strerror(errno));
  std::string bytes;
  char block[1 << 16];
  std::size_t n = 0;
  while ((n = std::fread(block, 1, sizeof block, f.get())) > 0) bytes.append(block, n);
  if (std::ferror(f.get()))
    throw InputError(path, 0, 0, std::string("cannot read: ") + std::strerror(errno));
  return parse_markers(bytes, path, detect_marker_format(path, bytes));
}

}  // namespace rotavg::io
