// The command-line forms of a selection: --rows A:B, --time T0:T1,
// --angle-about X,Y,Z|METHOD, --exclude-rows 3,17,20:25. Every message quotes the option and its
// value.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "rotavg/core/methods.hpp"
#include "rotavg/core/selection.hpp"

namespace rotavg {
namespace {

[[noreturn]] void refuse(const char* option, std::string_view text, const std::string& why) {
  throw std::invalid_argument(std::string(option) + " " + std::string(text) + ": " + why);
}

std::string_view trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

// The two sides of "A:B"; a form without exactly one colon is refused.
std::pair<std::string_view, std::string_view> sides(const char* option, std::string_view text,
                                                    const char* form) {
  const std::size_t colon = text.find(':');
  if (colon == std::string_view::npos || text.find(':', colon + 1) != std::string_view::npos)
    refuse(option, text, std::string("expected ") + form);
  return {trimmed(text.substr(0, colon)), trimmed(text.substr(colon + 1))};
}

std::size_t row_number(const char* option, std::string_view whole, std::string_view part) {
  const std::string s(part);
  if (s.empty() || s.find_first_not_of("0123456789") != std::string::npos)
    refuse(option, whole, "'" + s + "' is not a row number (0, 1, 2, ...)");
  errno = 0;
  const unsigned long long v = std::strtoull(s.c_str(), nullptr, 10);
  if (errno == ERANGE) refuse(option, whole, "row " + s + " is too large");
  return static_cast<std::size_t>(v);
}

double number(const char* option, std::string_view whole, std::string_view part, const char* what) {
  const std::string s(part);
  char* end = nullptr;
  const double v = std::strtod(s.c_str(), &end);
  if (s.empty() || end != s.c_str() + s.size()) refuse(option, whole, "'" + s + "' is not " + what);
  if (!std::isfinite(v)) refuse(option, whole, "'" + s + "' is not a finite number");
  return v;
}

}  // namespace

RowRange parse_row_range(std::string_view text) {
  const auto [a, b] = sides("--rows", text, "A:B (0-based rows, end excluded), A: or :B");
  RowRange r;
  if (!a.empty()) r.begin = row_number("--rows", text, a);
  if (!b.empty()) r.end = row_number("--rows", text, b);
  if (r.end && *r.end < r.begin) refuse("--rows", text, "the end is before the start");
  if (r.end && *r.end == r.begin)
    refuse("--rows", text, "the range is empty (the end row is excluded)");
  return r;
}

TimeRange parse_time_range(std::string_view text) {
  const auto [a, b] = sides("--time", text, "T0:T1 (seconds, both included), T0: or :T1");
  TimeRange t;
  if (!a.empty()) t.from = number("--time", text, a, "a time in seconds");
  if (!b.empty()) t.to = number("--time", text, b, "a time in seconds");
  if (t.to < t.from) refuse("--time", text, "the end is before the start");
  return t;
}

AngleAbout parse_angle_about(std::string_view text, AngleSign sign) {
  AngleAbout a;
  a.sign = sign;
  const std::string_view t = trimmed(text);
  if (find_method(t) != nullptr) {
    a.method = std::string(t);
    return a;
  }
  if (t.find(',') == std::string_view::npos) {
    std::string ids;
    for (const MethodInfo& m : method_catalog()) ids += (ids.empty() ? "" : ", ") + m.id;
    refuse("--angle-about", text, "neither a direction X,Y,Z nor a method id (" + ids + ")");
  }
  Vec3 v;
  std::string_view rest = t;
  for (int k = 0; k < 3; ++k) {
    const std::size_t comma = rest.find(',');
    if ((k < 2) != (comma != std::string_view::npos))
      refuse("--angle-about", text, "a direction has three components X,Y,Z");
    v[k] = number("--angle-about", text, trimmed(rest.substr(0, comma)), "a number");
    rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
  }
  const double n = v.norm();
  if (!(n > 0.0) || !std::isfinite(n))
    refuse("--angle-about", text, "the direction has no length (or one too large)");
  a.axis = v / n;
  return a;
}

std::vector<RowRange> parse_row_list(std::string_view text) {
  constexpr const char* option = "--exclude-rows";
  std::vector<RowRange> list;
  std::string_view rest = text;
  while (true) {
    const std::size_t comma = rest.find(',');
    const std::string_view item = trimmed(rest.substr(0, comma));
    if (item.empty()) refuse(option, text, "expected rows and ranges like 3,17,20:25");
    RowRange r;
    if (item.find(':') == std::string_view::npos) {
      r.begin = row_number(option, text, item);
      r.end = r.begin + 1;
    } else {
      const auto [a, b] = sides(option, item, "A:B (0-based rows, end excluded) or A:");
      if (a.empty()) refuse(option, text, "a range needs its first row (A:B or A:)");
      r.begin = row_number(option, text, a);
      if (!b.empty()) r.end = row_number(option, text, b);
      if (r.end && *r.end <= r.begin)
        refuse(option, text,
               "the range " + std::string(item) + " is empty (the end row is excluded)");
    }
    list.push_back(r);
    if (comma == std::string_view::npos) break;
    rest = rest.substr(comma + 1);
  }
  return list;
}

std::vector<bool> row_mask(const std::vector<RowRange>& list, std::size_t n) {
  std::vector<bool> mask(n, false);
  for (const RowRange& r : list) {
    const std::size_t end = r.end ? *r.end : n;
    if (r.begin >= n || end > n)
      throw std::invalid_argument("--exclude-rows: row " +
                                  std::to_string(std::max(r.begin, end - 1)) +
                                  " is past the end (the set has " + std::to_string(n) +
                                  " samples, rows 0 to " + std::to_string(n - 1) + ")");
    for (std::size_t i = r.begin; i < end; ++i) mask[i] = true;
  }
  return mask;
}

std::string row_list_text(const std::vector<bool>& mask) {
  std::string s;
  for (std::size_t i = 0; i < mask.size();) {
    if (!mask[i]) {
      ++i;
      continue;
    }
    std::size_t end = i;
    while (end < mask.size() && mask[end]) ++end;
    if (!s.empty()) s += ',';
    if (end - i >= 3) {
      s += std::to_string(i) + ":" + std::to_string(end);
    } else {
      for (std::size_t k = i; k < end; ++k) s += (k > i ? "," : "") + std::to_string(k);
    }
    i = end;
  }
  return s;
}

}  // namespace rotavg
