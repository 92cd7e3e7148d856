// Numbers as the figure's text writes them (the legend, the results text, the
// tick labels): printf's formats in one place. Internal to rotavg::render.
#pragma once

#include <cstddef>
#include <string>

#include "rotavg/core/text.hpp"

namespace rotavg::render::detail {

// fixed(0.5, 2) is "0.50", significant(0.0123, 2) "0.012": core/text.hpp's.
using rotavg::fixed;
using rotavg::significant;
// "2nd", "3rd", "10th", "21st": for "every 10th of the samples".
std::string ordinal(std::size_t k);

}  // namespace rotavg::render::detail
