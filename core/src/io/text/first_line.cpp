// The first lines of a table: where its first content line is and how its
// fields are separated.
#include "io/text/first_line.hpp"

#include <cstring>

#include "rotavg/core/io/input_error.hpp"

namespace rotavg::io::detail {

// The first line that is neither blank nor a comment.
std::optional<ContentLine> first_content_line(std::string_view text, const std::string& file) {
  std::size_t pos = 0;
  for (long line = 1; pos < text.size(); ++line) {
    const void* nl = std::memchr(text.data() + pos, '\n', text.size() - pos);
    const std::size_t end =
        nl ? static_cast<std::size_t>(static_cast<const char*>(nl) - text.data()) : text.size();
    std::size_t p = pos;
    while (p < end && is_blank(text[p])) ++p;
    if (p < end && text[p] != '#') return ContentLine{pos, end, line};
    if (end - pos > kMaxLineBytes) throw InputError(file, line, kTooLongColumn, too_long_message());
    pos = end + 1;
  }
  return std::nullopt;
}

// Comma if the line has one outside quotes and comments; else tab if it has
// one and no tab-separated field has blanks inside (a table aligned with a mix
// of tabs and spaces is whitespace-separated); else runs of blanks.
Dialect dialect_of(std::string_view line) {
  bool quoted = false, comma = false, tab = false, inner_blank = false;
  bool in_field = false, blank_after_text = false;
  for (char c : line) {
    if (c == '"') quoted = !quoted;
    if (quoted) continue;
    if (c == '#') break;
    comma = comma || c == ',';
    if (c == '\t') {
      tab = true;
      in_field = blank_after_text = false;
    } else if (is_blank(c)) {
      blank_after_text = blank_after_text || in_field;
    } else {
      inner_blank = inner_blank || blank_after_text;
      in_field = true;
    }
  }
  Dialect d;
  d.delim = comma ? ',' : tab && !inner_blank ? '\t' : ' ';
  return d;
}

std::size_t first_content_line_end(std::string_view prefix) {
  std::size_t pos = 0;
  while (pos < prefix.size()) {
    const void* nl = std::memchr(prefix.data() + pos, '\n', prefix.size() - pos);
    if (nl == nullptr) {  // a line too long is reported by make_layout
      return prefix.size() - pos > kMaxLineBytes ? prefix.size() : std::string_view::npos;
    }
    const auto end = static_cast<std::size_t>(static_cast<const char*>(nl) - prefix.data());
    if (end - pos > kMaxLineBytes) return end + 1;
    std::size_t p = pos;
    while (p < end && is_blank(prefix[p])) ++p;
    if (p < end && prefix[p] != '#') return end + 1;
    pos = end + 1;
  }
  return std::string_view::npos;
}

bool has_first_content_line(std::string_view prefix) {
  return first_content_line_end(prefix) != std::string_view::npos;
}

}  // namespace rotavg::io::detail
