// Which marker format a file holds, and reading one whole.
#include "rotavg/core/io/read_markers.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <memory>

#include "rotavg/core/io/sniff.hpp"

namespace rotavg::io {

MarkerFormat detect_marker_format(const std::string& path, std::string_view start) {
  switch (sniff(start, path)) {
    case FileKind::c3d:
      return MarkerFormat::c3d;
    case FileKind::trc:
      return MarkerFormat::trc;
    case FileKind::marker_csv:
      return MarkerFormat::csv;
    default:
      return MarkerFormat::none;
  }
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
