// Reading a PNG for comparison, with libpng's simplified API: any PNG (grey,
// palette, 16-bit, alpha) becomes 8-bit RGB, and a truncated or corrupt file
// is an error message, not a crash (VTK 9.1's vtkPNGReader frees twice on a
// truncated header). Bounded: at most kMaxPixels by the header, and at most
// kMaxBytes read (libpng reads chunks until IEND, so a pipe or device that
// never ends one would otherwise be read for ever).
#include <fcntl.h>
#include <png.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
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
// About what an 8192x8192 RGBA image takes uncompressed; rotavg's figures are a
// few hundred kilobytes.
constexpr std::uint64_t kMaxBytes = std::uint64_t(256) << 20;

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

// A read-only stream over a descriptor that fails (EFBIG) past kMaxBytes. Its
// first bytes, read ahead to check the signature (a pipe cannot be rewound),
// are given again first.
struct Bounded {
  int fd = -1;
  std::uint64_t read = 0;  // from `fd`, the signature included
  bool over = false;
  png_byte signature[8] = {};
  std::size_t replayed = 8;  // of the signature (8: none to give)
};

ssize_t read_fd(int fd, void* buffer, std::size_t size) {
  ssize_t n = 0;
  do {
    n = ::read(fd, buffer, size);
  } while (n < 0 && errno == EINTR);
  return n;
}

ssize_t bounded_read(void* cookie, char* buffer, std::size_t size) {
  Bounded& b = *static_cast<Bounded*>(cookie);
  if (b.replayed < sizeof b.signature) {
    const std::size_t n = std::min(size, sizeof b.signature - b.replayed);
    std::memcpy(buffer, b.signature + b.replayed, n);
    b.replayed += n;
    return ssize_t(n);
  }
  if (b.read >= kMaxBytes) {
    b.over = true;
    errno = EFBIG;
    return -1;
  }
  const ssize_t n =
      read_fd(b.fd, buffer, std::size_t(std::min<std::uint64_t>(size, kMaxBytes - b.read)));
  if (n > 0) b.read += std::uint64_t(n);
  return n;
}

int bounded_close(void* cookie) { return ::close(static_cast<Bounded*>(cookie)->fd); }

std::string too_large(const std::string& path) {
  return "larger than " + std::to_string(kMaxBytes >> 20) +
         " MiB, the most a PNG to compare may be: '" + path + "'";
}

}  // namespace

Image read_png(const std::string& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw std::runtime_error("'" + path + "' is a directory, not a PNG file");
  Bounded bounded;
  bounded.fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (bounded.fd < 0)
    throw std::runtime_error("cannot read '" + path + "': " + std::strerror(errno));
  struct stat st {};
  if (::fstat(bounded.fd, &st) == 0 && S_ISREG(st.st_mode) &&
      std::uint64_t(st.st_size) > kMaxBytes) {
    ::close(bounded.fd);
    throw std::runtime_error(std::to_string(st.st_size) + " bytes: " + too_large(path));
  }
  // The signature first: /dev/zero or a text file is refused after 8 bytes.
  while (bounded.read < sizeof bounded.signature) {
    const ssize_t n = read_fd(bounded.fd, bounded.signature + bounded.read,
                              sizeof bounded.signature - bounded.read);
    if (n <= 0) break;
    bounded.read += std::uint64_t(n);
  }
  if (bounded.read < sizeof bounded.signature || png_sig_cmp(bounded.signature, 0, 8) != 0) {
    ::close(bounded.fd);
    throw std::runtime_error("not a PNG file: '" + path + "'");
  }
  bounded.replayed = 0;
  const cookie_io_functions_t io{bounded_read, nullptr, nullptr, bounded_close};
  const std::unique_ptr<std::FILE, FileCloser> file(::fopencookie(&bounded, "rb", io));
  if (!file) {
    ::close(bounded.fd);
    throw std::runtime_error("cannot read '" + path + "': " + std::strerror(errno));
  }

  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  const auto fail = [&](const std::string& what) {
    const std::string message = png.message;
    png_image_free(&png);
    if (bounded.over) return std::runtime_error(too_large(path));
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
