// Counting a colour in a rendered image, for tests that look for a part of the figure.
#pragma once

#include <cmath>
#include <cstddef>

#include "rotavg/render/snapshot.hpp"

namespace rotavg::render::testing {

// Pixels of `im` within `tolerance` (the sum over channels, 0-255) of colour c.
inline std::size_t pixels_of(const Image& im, Rgb c, double tolerance = 40) {
  std::size_t n = 0;
  for (std::size_t i = 0; i + 2 < im.rgb.size(); i += 3)
    n += std::abs(im.rgb[i] - 255 * c.r) + std::abs(im.rgb[i + 1] - 255 * c.g) +
             std::abs(im.rgb[i + 2] - 255 * c.b) <
         tolerance;
  return n;
}

}  // namespace rotavg::render::testing
