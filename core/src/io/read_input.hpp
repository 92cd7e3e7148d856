// Where the bytes come from: text in memory, or a regular file read in small
// blocks with pread (no mapping of the whole file: on virtual machines the
// first touch of each mapped page is dear, and the blocks stay in cache).
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

#include "read_layout.hpp"
#include "read_rows.hpp"

namespace rotavg::io::detail {

class Input {
 public:
  virtual ~Input() = default;
  virtual std::size_t size() const = 0;
  // Up to `n` bytes from `offset`, in `scratch` if they must be copied.
  virtual std::string_view peek(std::size_t offset, std::size_t n, std::string& scratch) const = 0;
  // Parses the rows in [begin, end) (begin at a line start) into `out`; when
  // `out` is full, returns the offset of the row that did not fit, else `end`.
  virtual std::size_t parse(std::size_t begin, std::size_t end, long first_line,
                            const Layout& layout, ChunkOutput& out) const = 0;
};

std::unique_ptr<Input> memory_input(std::string_view text);
// "-" is standard input (read whole unless it is a regular file). Throws
// InputError naming `name` when the file cannot be opened or read.
std::unique_ptr<Input> open_input(const std::string& path, const std::string& name);

}  // namespace rotavg::io::detail
