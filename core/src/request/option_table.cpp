#include "rotavg/core/request/option_table.hpp"

#include <cstdlib>

namespace rotavg::request {

double fraction_from(const std::string& text, const std::string& refusal) {
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (text.empty() || end != text.c_str() + text.size() || !(x > 0 && x < 1))
    throw std::invalid_argument(refusal);
  return x;
}

}  // namespace rotavg::request
