// Reading a pipe, terminal or device (anything but a regular file) as it
// arrives: each block is checked at once for NUL bytes, invalid UTF-8 and a
// line longer than kMaxLineBytes, so `/dev/zero` or `/dev/urandom` is refused
// after its first block instead of filling memory. A stream that starts as a
// binary file rotavg reads (binary_magic.hpp) is read whole, unchecked.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "io/read_monitor.hpp"
#include "io/text/read_diagnostics.hpp"

namespace rotavg::io::detail {

// Checks text that grows at its end; `text` is all of it so far.
class StreamChecker {
 public:
  // Checks the bytes not checked yet; `final` when no more will come. The
  // first problem, with its position, once found.
  std::optional<Diag> check(std::string_view text, bool final);
  // Offset of the start of the line a problem is on (valid after one).
  std::size_t line_start() const { return line_start_; }

 private:
  std::size_t checked_ = 0;     // bytes checked, ending at a UTF-8 sequence boundary
  std::size_t line_start_ = 0;  // offset of the current line
  long line_ = 1;
};

struct StreamText {
  std::string text;  // everything read; cut before the problem's line when there is one
  std::optional<Diag> problem;
  bool binary = false;  // an array or C3D file by its first bytes: read raw
};

// Reads `fd` to its end, stopping early at the first problem of a text. Throws
// InputError naming `name` when reading fails or the bytes do not fit in
// memory, ReadCancelled through `monitor`.
StreamText read_stream(int fd, const std::string& name, const Monitor* monitor);

}  // namespace rotavg::io::detail
