// The one home of rotavg's small text helpers: UTF-8 decoding and the checks
// for text put into files meant for other programs (figure titles in SVG, PDF
// and EPS: valid UTF-8 holding only characters XML 1.0 allows), ASCII case
// folding, numbers as text and CSV fields.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace rotavg {

// One character of UTF-8 `text` at byte `i`, strictly (RFC 3629: no overlong
// forms, no surrogates, nothing past U+10FFFF); `length` 0 for an invalid
// sequence (skip one byte).
struct Utf8Char {
  char32_t code = 0;
  std::size_t length = 0;
};
Utf8Char decode_utf8(std::string_view text, std::size_t i);
// The characters of UTF-8 text (continuation bytes do not count).
std::size_t utf8_length(std::string_view text);

struct TextFault {
  std::size_t offset = 0;  // byte offset of the fault
  std::string what;        // "invalid UTF-8 byte 0xFF", "control character U+0001"
};

// The first byte sequence that is not strict UTF-8 (overlong forms,
// surrogates and code points past U+10FFFF included), or a character XML 1.0
// forbids: C0 controls other than tab, line feed and carriage return, U+FFFE
// and U+FFFF. Nothing when the text is fine.
std::optional<TextFault> find_text_fault(std::string_view text);

// `text` with every such fault replaced by U+FFFD (one per invalid sequence).
std::string repair_text(std::string_view text);

// ASCII case folding for names (format names, header columns, variables, file
// extensions): the locale must not change what a file means.
std::string lower_ascii(std::string_view text);
std::string upper_ascii(std::string_view text);

// Numbers as text, in the C locale's forms: printf's %.*g and %.*f, %.17g
// (reads back as the same double), and the shortest %.15g..%.17g that does.
std::string significant(double v, int digits);
std::string fixed(double v, int digits);
std::string exact_number(double v);
std::string round_trip_number(double v);

// A CSV field (RFC 4180): quoted, a quote doubled, when it holds a comma, a
// quote or a line break; csv_quoted always quotes.
std::string csv_field(std::string_view text);
std::string csv_quoted(std::string_view text);

}  // namespace rotavg
