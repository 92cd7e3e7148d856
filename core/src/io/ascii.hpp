// ASCII case folding for names (format names, header columns, variable and
// file extensions): the locale must not change what a file means.
#pragma once

#include <cctype>
#include <string>
#include <string_view>

namespace rotavg::io::detail {

inline std::string lower_ascii(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

inline std::string upper_ascii(std::string_view s) {
  std::string out(s);
  for (char& c : out) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return out;
}

}  // namespace rotavg::io::detail
