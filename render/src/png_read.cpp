// Reading a PNG for comparison, with libpng's simplified API: any PNG (grey,
// palette, 16-bit, alpha) becomes 8-bit RGB, and a truncated or corrupt file
// is an error message, not a crash (VTK 9.1's vtkPNGReader frees twice on a
// truncated header).
#include <png.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <vector>

#include "rotavg/render/image_compare.hpp"

namespace rotavg::render {
namespace {

// Beyond this a header is taken for a hostile one rather than a figure.
constexpr long kMaxPixels = 8192L * 8192L;

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

}  // namespace

Image read_png(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw std::runtime_error("'" + path + "' is a directory, not a PNG file");
  const std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.c_str(), "rb"));
  if (!file) throw std::runtime_error("cannot read '" + path + "': " + std::strerror(errno));
  png_byte signature[8] = {};
  if (std::fread(signature, 1, 8, file.get()) != 8 || png_sig_cmp(signature, 0, 8) != 0)
    throw std::runtime_error("not a PNG file: '" + path + "'");
  std::rewind(file.get());

  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  const auto fail = [&](const std::string& what) {
    const std::string message = png.message;
    png_image_free(&png);
    return std::runtime_error(what + ": '" + path + "'" +
                              (message.empty() ? "" : " (libpng: " + message + ")"));
  };
  if (!png_image_begin_read_from_stdio(&png, file.get()))
    throw fail("corrupt or truncated PNG file");
  if (long(png.width) * long(png.height) > kMaxPixels)
    throw fail("PNG too large to compare (at most 8192x8192 pixels)");
  png.format = PNG_FORMAT_RGBA;  // alpha dropped below, as the figures have none
  std::vector<png_byte> rgba(PNG_IMAGE_SIZE(png));
  if (!png_image_finish_read(&png, nullptr, rgba.data(), 0, nullptr))
    throw fail("corrupt or truncated PNG file");
  Image image;
  image.width = int(png.width);
  image.height = int(png.height);
  image.rgb.resize(std::size_t(image.width) * image.height * 3);
  for (std::size_t i = 0, n = std::size_t(image.width) * image.height; i < n; ++i)
    std::memcpy(&image.rgb[i * 3], &rgba[i * 4], 3);
  png_image_free(&png);
  return image;
}

}  // namespace rotavg::render
