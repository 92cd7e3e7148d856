// The central directory of a ZIP archive (what NumPy's savez and
// savez_compressed write: stored or deflated entries, ZIP64 sizes), and an
// entry's bytes as an Input of their own.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "io/read_input.hpp"

namespace rotavg::io::detail {

inline constexpr std::string_view kZipMagic = "PK\x03\x04";
inline constexpr std::string_view kEmptyZipMagic = "PK\x05\x06";

struct ZipEntry {
  std::string name;
  std::uint16_t method = 0;  // 0 stored, 8 deflated
  std::uint64_t compressed_size = 0;
  std::uint64_t size = 0;
  std::uint64_t header_offset = 0;  // of its local file header
};

// Throws InputError naming `file` and the byte offset of what is wrong.
std::vector<ZipEntry> read_zip_directory(const Input& zip, const std::string& file);

// The entry's uncompressed bytes: a window onto `zip` when stored, inflated
// into memory when deflated (at most `limit` bytes of it then: enough for a
// header). Throws InputError (`what` names the entry in messages).
std::unique_ptr<Input> open_zip_entry(const Input& zip, const ZipEntry& entry,
                                      const std::string& file, const std::string& what,
                                      std::size_t limit = SIZE_MAX);

}  // namespace rotavg::io::detail
