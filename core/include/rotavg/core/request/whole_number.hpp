// Whole numbers typed by the user (seeds, counts): decimal digits only, within
// a stated range. A C++ stream or CLI11 would read "-1" and anything past
// 2^64 - 1 as 18446744073709551615, "010" as octal and "true" as 1.
#pragma once

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

namespace rotavg::request {

inline constexpr std::uint64_t kMaxSeed = std::numeric_limits<std::uint64_t>::max();

// "must be a whole number from MIN to MAX".
inline std::string whole_number_range(std::uint64_t min, std::uint64_t max) {
  return "must be a whole number from " + std::to_string(min) + " to " + std::to_string(max);
}

// `text` as a decimal number in [min, max]; else std::invalid_argument
// "OPTION TEXT: REQUIREMENT" (by default whole_number_range).
inline std::uint64_t parse_whole_number(const std::string& text, const std::string& option,
                                        std::uint64_t min, std::uint64_t max,
                                        const std::string& requirement = "") {
  std::uint64_t v = 0;
  bool ok = !text.empty();
  for (const char c : text) {
    if (c < '0' || c > '9' || v > (kMaxSeed - static_cast<unsigned>(c - '0')) / 10) {
      ok = false;
      break;
    }
    v = v * 10 + static_cast<unsigned>(c - '0');
  }
  if (!ok || v < min || v > max)
    throw std::invalid_argument(option + " " + text + ": " +
                                (requirement.empty() ? whole_number_range(min, max) : requirement));
  return v;
}

}  // namespace rotavg::request
