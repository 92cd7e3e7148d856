#include "number_text.hpp"

namespace rotavg::render::detail {

std::string ordinal(std::size_t k) {
  const std::size_t tens = k % 100, ones = k % 10;
  const char* suffix = (tens >= 11 && tens <= 13) ? "th"
                       : ones == 1                ? "st"
                       : ones == 2                ? "nd"
                       : ones == 3                ? "rd"
                                                  : "th";
  return std::to_string(k) + suffix;
}

}  // namespace rotavg::render::detail
