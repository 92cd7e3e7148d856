// Perceptual image comparison for snapshot tests: a pixel differs when no
// pixel within `radius` of it in the other image is within `threshold` of its
// colour (both ways), so sub-pixel raster noise passes but a missing or
// recoloured line or a moved point does not.
#pragma once

#include <cstddef>
#include <string>

#include "rotavg/render/snapshot.hpp"

namespace rotavg::render {

struct CompareOptions {
  int threshold = 48;              // max channel difference still "the same colour", 0..255
  int radius = 1;                  // pixels of shift tolerated
  std::size_t max_differing = 40;  // differing pixels tolerated
};

struct CompareResult {
  bool same_size = false;
  std::size_t differing = 0;
  bool passed = false;
  Image diff;  // the expected image faded, differing pixels in red
};

CompareResult compare_images(const Image& expected, const Image& actual,
                             const CompareOptions& options = {});

// Throw std::runtime_error naming the file when it cannot be read or written:
// missing, a directory, not a PNG, truncated or corrupt. Any PNG is read
// (grey, palette, 16-bit; alpha is dropped). write_png writes through
// io::write_output_file.
Image read_png(const std::string& path);
void write_png(const Image& image, const std::string& path);

}  // namespace rotavg::render
