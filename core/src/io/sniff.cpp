// The first bytes of every kind of file rotavg reads (sniff.hpp), and when a
// stream has shown enough of them (binary_magic.hpp).
#include "rotavg/core/io/sniff.hpp"

#include <cstddef>
#include <optional>

#include "io/arrays/npy_header.hpp"
#include "io/arrays/zip_directory.hpp"
#include "io/binary_magic.hpp"
#include "io/markers/marker_columns.hpp"
#include "io/markers/marker_text.hpp"
#include "rotavg/core/io/output_file.hpp"

namespace rotavg::io {
namespace {

constexpr std::string_view kHdf5Magic("\x89HDF\r\n\x1a\n", 8);

bool is_mat(std::string_view head) {
  return head.size() >= kMatHeaderBytes && head.substr(0, 6) == "MATLAB" &&
         (head.substr(126, 2) == "IM" || head.substr(126, 2) == "MI");
}

// C3D: byte 2 is the key 0x50, byte 1 the parameter section's block, whose
// byte 4 is the processor type 84-86 (c3d.org, "The header section").
bool is_c3d(std::string_view start, const std::string& path) {
  const auto* b = reinterpret_cast<const unsigned char*>(start.data());
  if (start.size() < 2 || b[1] != 0x50 || b[0] < 2) return false;
  if (file_extension(path) == "c3d") return true;
  const std::size_t proc = (static_cast<std::size_t>(b[0]) - 1) * 512 + 3;
  return start.size() >= 512 && proc < start.size() && b[proc] >= 84 && b[proc] <= 86;
}

// Marker CSV: the first line that is neither blank nor a comment is a header
// of marker triples.
bool is_marker_csv(std::string_view text) {
  detail::LineCursor lines(text);
  while (std::optional<detail::TextLine> l = lines.next()) {
    const std::string_view t = l->text;
    if (t.find_first_not_of(" \t") == std::string_view::npos || t[0] == '#') continue;
    if (t.size() > 64 * 1024) return false;
    const auto fields = detail::split_fields(t, detail::marker_csv_separator(t));
    return detail::marker_columns(fields).has_value();
  }
  return false;
}

}  // namespace

FileKind sniff(std::string_view first_bytes, const std::string& path_for_extension_hints) {
  const std::string_view head = first_bytes;
  if (head.substr(0, detail::kNpyMagic.size()) == detail::kNpyMagic) return FileKind::npy;
  if (head.substr(0, 4) == detail::kZipMagic || head.substr(0, 4) == detail::kEmptyZipMagic)
    return FileKind::npz;
  if (is_mat(head)) return FileKind::mat;
  if (head.substr(0, kHdf5Magic.size()) == kHdf5Magic) return FileKind::hdf5;
  if (is_c3d(head, path_for_extension_hints)) return FileKind::c3d;
  const std::string_view text = head.substr(0, 3) == "\xEF\xBB\xBF" ? head.substr(3) : head;
  if (text.substr(0, 12) == "PathFileType") return FileKind::trc;
  if (is_marker_csv(text)) return FileKind::marker_csv;
  return FileKind::text;
}

std::size_t sniff_bytes_needed(std::string_view head) {
  if (head.empty()) return 1;
  const auto* b = reinterpret_cast<const unsigned char*>(head.data());
  switch (b[0]) {
    case 0x93:  // "\x93NUMPY"
      return 6;
    case 'P':  // "PK\x03\x04" (or an empty archive's "PK\x05\x06")
      return 4;
    case 0x89:  // HDF5
      return kHdf5Magic.size();
    case 'M':  // "MATLAB ..." and the byte order mark at 126
      return kMatHeaderBytes;
    default:
      break;
  }
  if (head.size() < 2) return 2;
  // C3D: byte 2 the key 0x50, byte 1 the parameter block whose byte 4 is the processor type.
  if (b[1] == 0x50 && b[0] >= 2) return (static_cast<std::size_t>(b[0]) - 1) * 512 + 4;
  return 0;
}

bool is_array(FileKind kind) {
  return kind == FileKind::npy || kind == FileKind::npz || kind == FileKind::mat;
}

bool is_markers(FileKind kind) {
  return kind == FileKind::c3d || kind == FileKind::trc || kind == FileKind::marker_csv;
}

bool is_binary(FileKind kind) {
  return is_array(kind) || kind == FileKind::hdf5 || kind == FileKind::c3d;
}

namespace detail {

Sniff sniff_binary(std::string_view head, bool final) {
  const std::size_t need = sniff_bytes_needed(head);
  if (need == 0) return Sniff::text;
  if (head.size() < need && !final) return Sniff::undecided;
  return is_binary(sniff(head)) ? Sniff::binary : Sniff::text;
}

}  // namespace detail
}  // namespace rotavg::io
