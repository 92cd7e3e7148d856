#include "io/text/read_text.hpp"

#include <fast_float/fast_float.h>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include <algorithm>
#include <charconv>
#include <cmath>

namespace rotavg::io::detail {

const char* parse_double(const char* p, const char* end, double& value) {
  const char* s = p;
  if (s < end && *s == '+') {  // fast_float, like std::from_chars, rejects a leading '+'
    ++s;
    if (s < end && *s == '-') return nullptr;
  }
  const fast_float::from_chars_result r = fast_float::from_chars(s, end, value);
  if (r.ec == std::errc::result_out_of_range) {  // too large to be a double
    value = HUGE_VAL;
    return r.ptr;
  }
  if (r.ec != std::errc() || r.ptr == s) return nullptr;
  return r.ptr;
}

const char* scan_field(const char* p, const char* end, const Dialect& d, FieldText& field) {
  field.quoted = false;
  if (p < end && *p == '"') {  // quoted: "" stands for one quote; no newlines inside
    const char* start = ++p;
    while (p < end && *p != '\n') {
      if (*p == '"') {
        if (p + 1 < end && p[1] == '"') {
          p += 2;
          continue;
        }
        break;
      }
      ++p;
    }
    if (p >= end || *p != '"') return nullptr;
    field.content = std::string_view(start, static_cast<std::size_t>(p - start));
    field.quoted = true;
    ++p;
    if (!d.whitespace()) {
      while (p < end && d.trims(*p)) ++p;
    }
    return p;
  }
  const char* start = p;
  while (p < end && !d.ends_field(*p)) ++p;
  const char* last = p;
  while (last > start && is_blank(last[-1])) --last;
  field.content = std::string_view(start, static_cast<std::size_t>(last - start));
  return p;
}

std::string field_string(const FieldText& field) {
  if (!field.quoted) return std::string(field.content);
  std::string s;
  s.reserve(field.content.size());
  for (std::size_t i = 0; i < field.content.size(); ++i) {
    s += field.content[i];
    if (field.content[i] == '"') ++i;  // skip the second quote of ""
  }
  return s;
}

bool quote_meets_newline(const char* quote, const char* end) {
  if (quote >= end || *quote != '"') return false;
  for (const char* p = quote + 1; p < end; ++p) {  // as scan_field reads it
    if (*p == '\n') return true;
    if (*p == '"') {
      if (p + 1 < end && p[1] == '"') {
        ++p;
        continue;
      }
      return false;
    }
  }
  return false;
}

std::optional<std::vector<LineField>> split_line(const char* begin, const char* end,
                                                 const Dialect& d, Diag& error,
                                                 bool newline_follows) {
  std::vector<LineField> fields;
  const char* p = begin;
  if (d.whitespace()) {
    while (p < end && is_blank(*p)) ++p;
    if (p == end || *p == '#') return fields;
  }
  for (;;) {
    if (!d.whitespace()) {
      while (p < end && d.trims(*p)) ++p;
    }
    LineField f;
    f.column = static_cast<long>(p - begin) + 1;
    FieldText text;
    const char* after = scan_field(p, end, d, text);
    if (after == nullptr) {
      error = {0, f.column,
               std::string("unterminated quote") + (newline_follows ? kQuoteLineBreak : "")};
      return std::nullopt;
    }
    if (after < end && !d.ends_field(*after)) {
      error = {0, static_cast<long>(after - begin) + 1, "unexpected text after a quoted field"};
      return std::nullopt;
    }
    f.text = field_string(text);
    f.quoted = text.quoted;
    fields.push_back(std::move(f));
    p = after;
    if (d.whitespace()) {
      while (p < end && is_blank(*p)) ++p;
      if (p == end || *p == '#') break;
    } else {
      if (p == end || *p == '#') break;
      ++p;  // the delimiter
    }
  }
  return fields;
}

namespace {

// Length of the valid UTF-8 sequence at s[i], 0 if invalid, -1 if cut off by the end.
int utf8_sequence(std::string_view s, std::size_t i) {
  const auto b0 = static_cast<unsigned char>(s[i]);
  if (b0 < 0x80) return 1;
  int n = 0;
  unsigned lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (b0 >= 0xC2 && b0 <= 0xDF) {
    n = 2;
  } else if (b0 >= 0xE0 && b0 <= 0xEF) {
    n = 3;
    if (b0 == 0xE0) lo = 0xA0;  // overlong
    if (b0 == 0xED) hi = 0x9F;  // surrogates
  } else if (b0 >= 0xF0 && b0 <= 0xF4) {
    n = 4;
    if (b0 == 0xF0) lo = 0x90;  // overlong
    if (b0 == 0xF4) hi = 0x8F;  // beyond U+10FFFF
  } else {
    return 0;
  }
  for (int k = 1; k < n; ++k) {
    if (i + k >= s.size()) return -1;
    const auto b = static_cast<unsigned char>(s[i + k]);
    if (k == 1 ? (b < lo || b > hi) : (b < 0x80 || b > 0xBF)) return 0;
  }
  return n;
}

}  // namespace

bool valid_utf8(std::string_view text) {
  for (std::size_t i = 0; i < text.size();) {
    const int n = utf8_sequence(text, i);
    if (n <= 0) return false;
    i += static_cast<std::size_t>(n);
  }
  return true;
}

std::string quoted_snippet(std::string_view text) {
  constexpr std::size_t kMax = 40;
  bool cut = false;
  if (text.size() > kMax) {
    std::size_t n = kMax;
    while (n > 0 && (static_cast<unsigned char>(text[n]) & 0xC0) == 0x80) --n;
    text = text.substr(0, n);
    cut = true;
  }
  const bool utf8 = valid_utf8(text);
  std::string s = "'";
  for (char c : text) {
    const auto b = static_cast<unsigned char>(c);
    if (b < 0x20 || b == 0x7F || (b >= 0x80 && !utf8)) {
      static const char* hex = "0123456789abcdef";
      s += "\\x";
      s += hex[b >> 4];
      s += hex[b & 15];
    } else {
      s += c;
    }
  }
  s += cut ? "...'" : "'";
  return s;
}

std::string number_text(double v) {
  char buf[64];
  const std::to_chars_result r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::size_t count_newlines(const char* begin, const char* end) {
  std::size_t n = 0;
  const char* p = begin;
#if defined(__SSE2__)
  // Byte lanes count up to 255 matches (a match is -1), then fold into 64 bits.
  const __m128i nl = _mm_set1_epi8('\n');
  const __m128i zero = _mm_setzero_si128();
  __m128i total = zero;
  while (end - p >= 16) {
    __m128i lanes = zero;
    for (int k = 0; k < 255 && end - p >= 16; ++k, p += 16) {
      const __m128i block = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p));
      lanes = _mm_sub_epi8(lanes, _mm_cmpeq_epi8(block, nl));
    }
    total = _mm_add_epi64(total, _mm_sad_epu8(lanes, zero));
  }
  n = static_cast<std::size_t>(_mm_cvtsi128_si64(total)) +
      static_cast<std::size_t>(_mm_cvtsi128_si64(_mm_unpackhi_epi64(total, total)));
#endif
  for (; p < end; ++p) n += *p == '\n';
  return n;
}

Diag position_of(const char* begin, const char* at, long first_line) {
  Diag d;
  d.line = first_line + static_cast<long>(count_newlines(begin, at));
  const char* line_start = at;
  while (line_start > begin && line_start[-1] != '\n') --line_start;
  d.column = static_cast<long>(at - line_start) + 1;
  return d;
}

const char* find_binary_byte(const char* begin, const char* end, bool end_is_final,
                             const char** cut) {
  const char* p = begin;
  if (cut != nullptr) *cut = nullptr;
  for (;;) {
#if defined(__SSE2__)
    // 64 bytes at a time: any byte with its top bit set or equal to zero.
    const __m128i zero = _mm_setzero_si128();
    while (end - p >= 64) {
      const auto* v = reinterpret_cast<const __m128i*>(p);
      const __m128i a = _mm_loadu_si128(v), b = _mm_loadu_si128(v + 1);
      const __m128i c = _mm_loadu_si128(v + 2), d = _mm_loadu_si128(v + 3);
      const __m128i high = _mm_or_si128(_mm_or_si128(a, b), _mm_or_si128(c, d));
      const __m128i nul =
          _mm_or_si128(_mm_or_si128(_mm_cmpeq_epi8(a, zero), _mm_cmpeq_epi8(b, zero)),
                       _mm_or_si128(_mm_cmpeq_epi8(c, zero), _mm_cmpeq_epi8(d, zero)));
      if (_mm_movemask_epi8(_mm_or_si128(high, nul)) != 0) break;
      p += 64;
    }
#endif
    const char* stop = end - p > 64 ? p + 64 : end;  // never past the end (nor off null)
    while (p < stop && static_cast<unsigned char>(*p) - 1u < 0x7Fu) ++p;  // 0x01..0x7F
    if (p == end) return nullptr;
    if (p == stop) continue;
    if (*p == '\0') return p;
    const std::string_view rest(p, static_cast<std::size_t>(end - p));
    const int len = utf8_sequence(rest, 0);
    if (len == 0) return p;
    if (len < 0) {
      if (end_is_final) return p;
      if (cut != nullptr) *cut = p;
      return nullptr;
    }
    p += len;
  }
}

std::string binary_message(const char* at) {
  return *at == '\0' ? "binary data (NUL byte), not a text table"
                     : "binary data (invalid UTF-8), not a text table";
}

std::optional<Diag> find_binary(std::string_view text, std::size_t limit) {
  if (text.substr(0, 2) == "\xFF\xFE" || text.substr(0, 2) == "\xFE\xFF") {
    return Diag{1, 1, "UTF-16 text: save it as UTF-8 (or ASCII)"};
  }
  const std::size_t n = std::min(text.size(), limit);
  // A sequence cut off at `limit` is complete in the text beyond it.
  const char* cut = nullptr;
  const char* bad = find_binary_byte(text.data(), text.data() + n, n == text.size(),
                                     n < text.size() ? &cut : nullptr);
  if (bad == nullptr && cut != nullptr) {
    const char* e = std::min(text.data() + text.size(), cut + 4);
    bad = find_binary_byte(cut, e, e == text.data() + text.size());
  }
  if (bad == nullptr) return std::nullopt;
  Diag d = position_of(text.data(), bad, 1);
  d.message = binary_message(bad);
  return d;
}

}  // namespace rotavg::io::detail
