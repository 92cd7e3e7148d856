#include "vector_text.hpp"

#include "rotavg/core/text.hpp"

namespace rotavg::render::detail {
namespace {

thread_local TextEncoding g_encoding = TextEncoding::utf8;

// The next code point of UTF-8 `s` at `i` (advanced); U+FFFD for a bad byte.
char32_t next_code_point(const std::string& s, std::size_t& i) {
  const Utf8Char c = decode_utf8(s, i);
  i += c.length == 0 ? 1 : c.length;
  return c.length == 0 ? char32_t(0xFFFD) : c.code;
}

// What a standard font can show for `c`, in ASCII (VTK checks every text it
// lays out for valid UTF-8, so no byte above 0x7F may be left): a PDF octal
// escape for a character of MacRoman, which GL2PS passes through; words else.
std::string spelt(char32_t c, TextEncoding e) {
  const bool mac = e == TextEncoding::mac_roman;
  switch (c) {
    case 0x00B0:
      return mac ? "\\241" : "deg";  // degree: StandardEncoding has none
    case 0x00B7:
      return mac ? "\\341" : " ";  // middle dot
    case 0x00B1:
      return mac ? "\\261" : "+/-";
    case 0x00B5:
      return mac ? "\\265" : "u";  // micro
    case 0x00D7:
      return "x";
    case 0x2212:
      return "-";  // minus
    case 0x2013:
      return "-";  // en dash
    case 0x2014:
      return "--";
    case 0x2264:
      return "<=";
    case 0x2265:
      return ">=";
    case 0x2248:
      return "~";
    case 0x03C0:
      return "pi";
    case 0x03C6:
      return "phi";
    case 0x03B8:
      return "theta";
    case 0x03C3:
      return "sigma";
    case 0x03BC:
      return "mu";
    case 0x03C9:
      return "omega";
    case 0x0394:
      return "Delta";
    default:
      return "?";
  }
}

}  // namespace

std::string encode_text(const std::string& text, TextEncoding encoding) {
  if (encoding == TextEncoding::utf8) return text;
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    const char32_t c = next_code_point(text, i);
    if (c < 0x80)
      out += static_cast<char>(c);
    else if (c == 0x00B0 && encoding == TextEncoding::standard && !out.empty() &&
             out.back() != '(' && out.back() != ' ')
      out += " deg";  // "0.5 deg", but "(deg)"
    else
      out += spelt(c, encoding);
  }
  return out;
}

TextEncoding vector_text_encoding() { return g_encoding; }

VectorTextScope::VectorTextScope(TextEncoding encoding) : previous_(g_encoding) {
  g_encoding = encoding;
}

VectorTextScope::~VectorTextScope() { g_encoding = previous_; }

}  // namespace rotavg::render::detail
