// Strict UTF-8 and XML 1.0 character checks for text written into figures.
#include "rotavg/core/text.hpp"

#include <cstdio>

namespace rotavg {
namespace {

struct Decoded {
  char32_t code = 0;
  std::size_t length = 0;  // 0: invalid sequence (one byte to skip)
};

// Decodes the UTF-8 sequence at text[i] (RFC 3629: no overlongs, no
// surrogates, nothing past U+10FFFF).
Decoded decode(std::string_view text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char b0 = byte(i);
  if (b0 < 0x80) return {b0, 1};
  std::size_t n = 0;
  char32_t code = 0, min = 0;
  if (b0 >= 0xC2 && b0 <= 0xDF) {
    n = 2, code = b0 & 0x1F, min = 0x80;
  } else if (b0 >= 0xE0 && b0 <= 0xEF) {
    n = 3, code = b0 & 0x0F, min = 0x800;
  } else if (b0 >= 0xF0 && b0 <= 0xF4) {
    n = 4, code = b0 & 0x07, min = 0x10000;
  } else {
    return {};
  }
  if (i + n > text.size()) return {};
  for (std::size_t k = 1; k < n; ++k) {
    const unsigned char b = byte(i + k);
    if ((b & 0xC0) != 0x80) return {};
    code = (code << 6) | (b & 0x3F);
  }
  if (code < min || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF)) return {};
  return {code, n};
}

bool xml_forbidden(char32_t c) {
  return (c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0xFFFE || c == 0xFFFF;
}

}  // namespace

std::optional<TextFault> find_text_fault(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const Decoded d = decode(text, i);
    char buf[48];
    if (d.length == 0) {
      std::snprintf(buf, sizeof buf, "invalid UTF-8 byte 0x%02X",
                    unsigned(static_cast<unsigned char>(text[i])));
      return TextFault{i, buf};
    }
    if (xml_forbidden(d.code)) {
      std::snprintf(buf, sizeof buf, "control character U+%04X", unsigned(d.code));
      return TextFault{i, buf};
    }
    i += d.length;
  }
  return std::nullopt;
}

std::string repair_text(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const Decoded d = decode(text, i);
    if (d.length == 0 || xml_forbidden(d.code)) {
      out += "\xEF\xBF\xBD";  // U+FFFD
      i += d.length == 0 ? 1 : d.length;
      continue;
    }
    out.append(text, i, d.length);
    i += d.length;
  }
  return out;
}

}  // namespace rotavg
