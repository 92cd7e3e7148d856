// The first lines of a table: where its first content line (neither blank nor
// a comment: the header or the first row) is, and how its fields are separated.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

#include "io/text/read_text.hpp"

namespace rotavg::io::detail {

struct ContentLine {
  std::size_t begin = 0, end = 0;  // byte offsets, end at the newline
  long line = 0;
};

// The first content line of `text`; throws InputError naming `file` at a line
// before it that is too long.
std::optional<ContentLine> first_content_line(std::string_view text, const std::string& file);

// Comma, tab or blanks, from the first content line.
Dialect dialect_of(std::string_view line);

// Whether `prefix` of a longer text is enough for make_layout: it holds the
// first content line with its newline (or a line too long to be one).
bool has_first_content_line(std::string_view prefix);
// Offset just after the first content line (or a line too long), npos if none.
std::size_t first_content_line_end(std::string_view prefix);

}  // namespace rotavg::io::detail
