// Low-level scanning of delimited text: fields, numbers, quoting, and the
// checks that tell text from binary junk. No allocation on the fast path.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/text/read_diagnostics.hpp"

namespace rotavg::io::detail {

// No legitimate rotation row comes near this; longer means the file is not a table.
constexpr std::size_t kMaxLineBytes = 64 * 1024;
// "line longer than ...": the column is the first byte beyond the limit.
constexpr long kTooLongColumn = static_cast<long>(kMaxLineBytes) + 1;
inline std::string too_long_message() {
  return "line longer than " + std::to_string(kMaxLineBytes) + " bytes: not a rotation table";
}
// Bytes at the start checked for NUL and invalid UTF-8.
constexpr std::size_t kBinaryCheckBytes = 64 * 1024;

inline bool is_blank(char c) {
  return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v';
}

// How fields are separated: ',' or '\t' (blanks around fields trimmed), or
// ' ' meaning runs of blanks.
struct Dialect {
  char delim = ',';
  bool whitespace() const { return delim == ' '; }
  bool trims(char c) const { return is_blank(c) && c != delim; }
  // A field ends here (unquoted): separator, comment, end of line.
  bool ends_field(char c) const {
    return c == '\n' || c == '#' || (whitespace() ? is_blank(c) : c == delim);
  }
};

// Parses a decimal number (fast_float, plus a leading '+') at p. Returns the
// end of the number, or nullptr when no number starts at p.
const char* parse_double(const char* p, const char* end, double& value);

// One field at p (leading blanks already skipped). `content` is the text
// without surrounding blanks and quotes ("" inside quotes left doubled);
// returns the position after the field and its trailing blanks, or nullptr
// for an unterminated quote.
struct FieldText {
  std::string_view content;
  bool quoted = false;
};
const char* scan_field(const char* p, const char* end, const Dialect& d, FieldText& field);
// The content with "" unescaped when quoted.
std::string field_string(const FieldText& field);
// Whether the quoted field opening at `quote` meets a newline before its
// closing quote (what an RFC 4180 field over several lines does).
bool quote_meets_newline(const char* quote, const char* end);
// What to add to "unterminated quote" when the line ends inside the quotes:
// rotavg reads a line at a time, so a field over several lines is refused.
inline constexpr const char* kQuoteLineBreak =
    ": it does not close on its line (line breaks inside quoted fields are not supported)";

// The fields of one line, for the header and the first row (slow path).
struct LineField {
  std::string text;  // unquoted
  long column = 0;   // 1-based byte column of the field's start
  bool quoted = false;
};
// Splits [begin, end) (one line without its newline, `newline_follows` when it
// has one) into fields; a `#` outside quotes ends the line. Returns nullopt and
// sets `error` on an unterminated quote.
std::optional<std::vector<LineField>> split_line(const char* begin, const char* end,
                                                 const Dialect& d, Diag& error,
                                                 bool newline_follows = false);

// 'text' for messages: control bytes escaped, long text cut short.
std::string quoted_snippet(std::string_view text);
// Shortest decimal that reads back as the same double, for messages.
std::string number_text(double v);

bool valid_utf8(std::string_view text);

// The first byte in [begin, end) that makes the text binary (a NUL byte or
// the start of invalid UTF-8), or nullptr. Plain ASCII is skipped 64 bytes
// at a time; only bytes >= 0x80 are decoded. A sequence cut off by `end`
// counts as invalid only when `end_is_final` (else the caller feeds it again
// with the rest; `*cut` then points at it).
const char* find_binary_byte(const char* begin, const char* end, bool end_is_final = true,
                             const char** cut = nullptr);
// What find_binary_byte found at `at`, as a message.
std::string binary_message(const char* at);
// UTF-16 byte order marks at the start, then NUL bytes or invalid UTF-8 in the
// first `limit` bytes: the position and what was found.
std::optional<Diag> find_binary(std::string_view text, std::size_t limit = kBinaryCheckBytes);

// Number of '\n' in [begin, end), 16 bytes at a time.
std::size_t count_newlines(const char* begin, const char* end);

// Position of `at` as 1-based line and byte column, counting from `begin`
// (which is at the start of line `first_line`).
Diag position_of(const char* begin, const char* at, long first_line);

}  // namespace rotavg::io::detail
