// The header of a NumPy .npy array (format versions 1.0, 2.0 and 3.0): magic,
// version, header length, then a Python dict literal with 'descr',
// 'fortran_order' and 'shape'.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace rotavg::io::detail {

inline constexpr std::string_view kNpyMagic = "\x93NUMPY";

struct NpyHeader {
  std::string descr;  // as written, e.g. "<f8"
  std::size_t item_size = 0;
  bool swap_bytes = false;
  bool fortran_order = false;
  std::vector<std::size_t> shape;
  std::size_t data_offset = 0;  // from the start of the .npy
};

// The bytes of magic, version, length and header dict, from the first 12
// bytes of a .npy; 0 when they are not those of a .npy.
std::size_t npy_header_size(std::string_view first);

// Parses the header at the start of `bytes` (the whole .npy or at least its
// header). Throws InputError naming `file` (and `what`, e.g. "entry 'R.npy'",
// in front of the message when not empty) and the byte offset (from
// `base`, where the .npy starts in the file) of what is wrong: a bad magic,
// version, length or dict, or a dtype other than float32/float64.
NpyHeader parse_npy_header(std::string_view bytes, const std::string& file, const std::string& what,
                           std::size_t base);

}  // namespace rotavg::io::detail
