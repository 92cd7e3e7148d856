#include "io/binary_magic.hpp"

#include <cstddef>
#include <string>

#include "io/arrays/read_mat.hpp"
#include "io/arrays/read_npy.hpp"
#include "rotavg/core/io/read_markers.hpp"

namespace rotavg::io::detail {
namespace {

constexpr std::string_view kHdf5Magic("\x89HDF\r\n\x1a\n", 8);

// The bytes a candidate needs before it can be told apart from text; 0: no candidate.
std::size_t bytes_needed(std::string_view head) {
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
      return 128;
    default:
      break;
  }
  if (head.size() < 2) return 2;
  // C3D: byte 2 the key 0x50, byte 1 the parameter block whose byte 4 is the processor type.
  if (b[1] == 0x50 && b[0] >= 2) return (static_cast<std::size_t>(b[0]) - 1) * 512 + 4;
  return 0;
}

bool is_binary(std::string_view head) {
  return is_npy(head) || is_npz(head) || is_mat(head) || is_hdf5(head) ||
         detect_marker_format("", head) == MarkerFormat::c3d;
}

}  // namespace

bool is_hdf5(std::string_view head) { return head.substr(0, kHdf5Magic.size()) == kHdf5Magic; }

Sniff sniff_binary(std::string_view head, bool final) {
  const std::size_t need = bytes_needed(head);
  if (need == 0) return Sniff::text;
  if (head.size() < need && !final) return Sniff::undecided;
  return is_binary(head) ? Sniff::binary : Sniff::text;
}

}  // namespace rotavg::io::detail
