#include "io/markers/marker_text.hpp"

#include <fast_float/fast_float.h>

#include <cctype>
#include <cmath>

#include "rotavg/core/text.hpp"

namespace rotavg::io::detail {

LineCursor::LineCursor(std::string_view text) : text_(text) {
  if (text_.substr(0, 3) == "\xEF\xBB\xBF") at_ = 3;  // a UTF-8 byte order mark
}

std::optional<TextLine> LineCursor::next() {
  if (at_ >= text_.size()) return std::nullopt;
  std::size_t end = text_.find('\n', at_);
  if (end == std::string_view::npos) end = text_.size();
  std::string_view line = text_.substr(at_, end - at_);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  at_ = end + 1;
  return TextLine{line, ++line_};
}

std::vector<Field> split_fields(std::string_view line, char separator) {
  std::vector<Field> fields;
  const auto blank = [](char c) { return c == ' ' || c == '\t'; };
  std::size_t i = 0;
  if (separator == ' ') {
    while (i < line.size()) {
      while (i < line.size() && blank(line[i])) ++i;
      if (i >= line.size()) break;
      const std::size_t b = i;
      while (i < line.size() && !blank(line[i])) ++i;
      fields.push_back({line.substr(b, i - b), static_cast<long>(b) + 1});
    }
    return fields;
  }
  for (;;) {
    const std::size_t end = std::min(line.find(separator, i), line.size());
    std::size_t b = i, e = end;
    while (b < e && (blank(line[b]) || line[b] == '"')) ++b;
    while (e > b && (blank(line[e - 1]) || line[e - 1] == '"')) --e;
    fields.push_back({line.substr(b, e - b), static_cast<long>(i) + 1});
    if (end >= line.size()) break;
    i = end + 1;
  }
  return fields;
}

std::optional<double> gap_or_number(const Field& f, const std::string& file, long line) {
  if (f.text.empty()) return std::nullopt;
  const std::string low = lower_ascii(f.text);
  if (low == "nan" || low == "-nan" || low == "na") return std::nullopt;
  return number_field(f, file, line, "a coordinate");
}

double number_field(const Field& f, const std::string& file, long line, const std::string& what) {
  const char* s = f.text.data();
  const char* end = s + f.text.size();
  if (s < end && *s == '+') ++s;
  double v = 0.0;
  const fast_float::from_chars_result r = fast_float::from_chars(s, end, v);
  if (r.ec != std::errc() || r.ptr != end || !std::isfinite(v) || f.text.empty())
    throw InputError(file, line, f.column,
                     "'" + std::string(f.text.substr(0, 40)) + "' is not a number (" + what + ")");
  return v;
}

}  // namespace rotavg::io::detail
