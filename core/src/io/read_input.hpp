// Where the bytes come from: text in memory, or a regular file read in small
// blocks with pread (no mapping of the whole file: on virtual machines the
// first touch of each mapped page is dear, and the blocks stay in cache), or
// a pipe or device read as it arrives (read_stream.hpp).
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "io/read_monitor.hpp"
#include "io/text/read_layout.hpp"
#include "io/text/read_rows.hpp"

namespace rotavg::io::detail {

class Input {
 public:
  virtual ~Input() = default;
  virtual std::size_t size() const = 0;
  // Up to `n` bytes from `offset`, in `scratch` if they must be copied.
  virtual std::string_view peek(std::size_t offset, std::size_t n, std::string& scratch) const = 0;
  // Parses the rows in [begin, end) (begin at a line start) into `out`; when
  // `out` is full, returns the offset of the row that did not fit, else `end`.
  // Tells `monitor` (if any) of each block parsed, which may throw ReadCancelled.
  virtual std::size_t parse(std::size_t begin, std::size_t end, long first_line,
                            const Layout& layout, ChunkOutput& out, Monitor* monitor) const = 0;
};

std::unique_ptr<Input> memory_input(std::string_view text);
// The same, holding its bytes (an inflated .npz entry).
std::unique_ptr<Input> owned_memory_input(std::string&& bytes);

struct OpenedInput {
  std::unique_ptr<Input> input;
  // A pipe or device whose bytes turned bad at this point: `input` holds the
  // lines before it (read_stream.hpp).
  std::optional<Diag> problem;
  bool streamed = false;  // read from a pipe or device into memory: no file to open again
};
// "-" (and /dev/stdin) is standard input. A regular file is read in blocks; anything else is
// read as it arrives, checked on the way. Throws InputError naming `name`
// when the file cannot be opened or read, ReadCancelled through `monitor`.
OpenedInput open_input(const std::string& path, const std::string& name, const Monitor* monitor);

}  // namespace rotavg::io::detail
