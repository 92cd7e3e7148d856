// Thresholded per-pixel comparison with a shift tolerance, and writing the
// PNG of its difference image (reading: png_read.cpp).
#include "rotavg/render/image_compare.hpp"

#include <vtkImageData.h>
#include <vtkNew.h>
#include <vtkPNGWriter.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string_view>

#include "rotavg/core/io/output_file.hpp"

namespace rotavg::render {

namespace {

bool close(const unsigned char* a, const unsigned char* b, int threshold) {
  for (int c = 0; c < 3; ++c)
    if (std::abs(int(a[c]) - int(b[c])) > threshold) return false;
  return true;
}

// Is pixel (x, y) of `a` matched by some pixel of `b` within `radius`?
bool matched(const Image& a, const Image& b, int x, int y, int radius, int threshold) {
  const unsigned char* p = &a.rgb[(std::size_t(y) * a.width + x) * 3];
  for (int dy = -radius; dy <= radius; ++dy) {
    const int yy = y + dy;
    if (yy < 0 || yy >= b.height) continue;
    for (int dx = -radius; dx <= radius; ++dx) {
      const int xx = x + dx;
      if (xx < 0 || xx >= b.width) continue;
      if (close(p, &b.rgb[(std::size_t(yy) * b.width + xx) * 3], threshold)) return true;
    }
  }
  return false;
}

}  // namespace

CompareResult compare_images(const Image& expected, const Image& actual,
                             const CompareOptions& options) {
  CompareResult result;
  result.same_size = expected.width == actual.width && expected.height == actual.height &&
                     expected.rgb.size() == actual.rgb.size();
  if (!result.same_size) {
    result.differing = std::size_t(std::max(expected.width, actual.width)) *
                       std::max(expected.height, actual.height);
    return result;
  }
  result.diff = expected;
  for (int y = 0; y < expected.height; ++y) {
    for (int x = 0; x < expected.width; ++x) {
      unsigned char* d = &result.diff.rgb[(std::size_t(y) * expected.width + x) * 3];
      // Both ways: a line missing from `actual` and a line added to it.
      const bool differs = !matched(expected, actual, x, y, options.radius, options.threshold) ||
                           !matched(actual, expected, x, y, options.radius, options.threshold);
      if (differs) {
        ++result.differing;
        d[0] = 255;
        d[1] = d[2] = 0;
      } else {
        for (int c = 0; c < 3; ++c) d[c] = static_cast<unsigned char>(191 + d[c] / 4);
      }
    }
  }
  result.passed = result.differing <= options.max_differing;
  return result;
}

void write_png(const Image& image, const std::string& path) {
  vtkNew<vtkImageData> data;
  data->SetDimensions(image.width, image.height, 1);
  data->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* dst = static_cast<unsigned char*>(data->GetScalarPointer());
  const std::size_t row = std::size_t(image.width) * 3;
  for (int y = 0; y < image.height; ++y)
    std::memcpy(dst + row * (image.height - 1 - y), image.rgb.data() + row * y, row);
  vtkNew<vtkPNGWriter> writer;
  writer->WriteToMemoryOn();
  writer->SetInputData(data);
  writer->Write();
  vtkUnsignedCharArray* png = writer->GetResult();
  if (writer->GetErrorCode() != 0 || !png || png->GetNumberOfValues() == 0)
    throw std::runtime_error(path + ": encoding the PNG failed");
  io::write_output_file(path, std::string_view(reinterpret_cast<const char*>(png->GetPointer(0)),
                                               std::size_t(png->GetNumberOfValues())));
}

}  // namespace rotavg::render
