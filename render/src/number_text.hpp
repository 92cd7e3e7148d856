// Numbers as the figure's text writes them (the legend, the results text, the
// tick labels): printf's formats in one place. Internal to rotavg::render.
#pragma once

#include <cstddef>
#include <string>

namespace rotavg::render::detail {

// `digits` decimals: fixed(0.5, 2) is "0.50".
std::string fixed(double v, int digits);
// `digits` significant digits, as the legend quotes a size: 4.5, 0.012.
std::string significant(double v, int digits);
// "2nd", "3rd", "10th", "21st": for "every 10th of the samples".
std::string ordinal(std::size_t k);

}  // namespace rotavg::render::detail
