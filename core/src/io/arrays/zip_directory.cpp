#include "io/arrays/zip_directory.hpp"

#include <zlib.h>

#include <algorithm>
#include <stdexcept>

#include "rotavg/core/io/input_error.hpp"

namespace rotavg::io::detail {
namespace {

constexpr std::size_t kEndRecordBytes = 22;
constexpr std::size_t kMaxCommentBytes = 65535;
constexpr std::size_t kCentralBytes = 46;
constexpr std::size_t kLocalBytes = 30;
constexpr std::uint32_t kMax32 = 0xFFFFFFFF;

std::uint64_t little(std::string_view b, std::size_t at, std::size_t n) {
  std::uint64_t v = 0;
  for (std::size_t k = n; k-- > 0;) v = v * 256 + static_cast<unsigned char>(b[at + k]);
  return v;
}

InputError zip_error(const std::string& file, std::uint64_t at, const std::string& message) {
  return InputError(file, 0, 0, "byte offset " + std::to_string(at) + ": " + message);
}

// Exactly `n` bytes at `at`, else a truncation error.
std::string_view bytes_at(const Input& zip, std::uint64_t at, std::size_t n, std::string& scratch,
                          const std::string& file, const char* what) {
  const std::string_view b =
      at <= zip.size() ? zip.peek(static_cast<std::size_t>(at), n, scratch) : std::string_view();
  if (b.size() < n) throw zip_error(file, at, std::string("truncated .npz: ") + what);
  return b;
}

class WindowInput final : public Input {
 public:
  WindowInput(const Input& base, std::size_t start, std::size_t size)
      : base_(base), start_(start), size_(size) {}
  std::size_t size() const override { return size_; }
  std::string_view peek(std::size_t offset, std::size_t n, std::string& scratch) const override {
    if (offset >= size_) return {};
    return base_.peek(start_ + offset, std::min(n, size_ - offset), scratch);
  }
  std::size_t parse(std::size_t, std::size_t, long, const Layout&, ChunkOutput&,
                    Monitor*) const override {
    throw std::logic_error("an .npz entry holds no text rows");
  }

 private:
  const Input& base_;
  std::size_t start_, size_;
};

std::string inflate_entry(const Input& zip, std::uint64_t at, const ZipEntry& e,
                          const std::string& file, const std::string& what, std::size_t limit) {
  const std::size_t want = static_cast<std::size_t>(std::min<std::uint64_t>(e.size, limit));
  std::string out(want, '\0');
  z_stream z{};
  if (inflateInit2(&z, -MAX_WBITS) != Z_OK) throw InputError(file, 0, 0, "zlib: out of memory");
  std::string scratch;
  std::uint64_t done = 0;
  int rc = Z_OK;
  z.next_out = reinterpret_cast<Bytef*>(out.data());
  z.avail_out = static_cast<uInt>(std::min<std::size_t>(want, 1u << 30));
  while (z.total_out < want && rc != Z_STREAM_END) {
    if (z.avail_in == 0) {
      const std::size_t n =
          static_cast<std::size_t>(std::min<std::uint64_t>(e.compressed_size - done, 1 << 18));
      if (n == 0) break;
      const std::string_view in = bytes_at(zip, at + done, n, scratch, file, "deflated data");
      done += n;
      z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(in.data()));
      z.avail_in = static_cast<uInt>(in.size());
    }
    if (z.avail_out == 0) {
      z.next_out = reinterpret_cast<Bytef*>(out.data()) + z.total_out;
      z.avail_out = static_cast<uInt>(std::min<std::size_t>(want - z.total_out, 1u << 30));
    }
    rc = inflate(&z, Z_NO_FLUSH);
    if (rc != Z_OK && rc != Z_STREAM_END && rc != Z_BUF_ERROR) {
      const std::string why = z.msg != nullptr ? z.msg : "corrupt data";
      inflateEnd(&z);
      throw InputError(file, 0, 0, what + ": deflated data: " + why);
    }
    if (rc == Z_BUF_ERROR && z.avail_in != 0 && z.avail_out != 0) break;
  }
  const std::size_t got = static_cast<std::size_t>(z.total_out);
  inflateEnd(&z);
  if (got < want) {
    throw InputError(file, 0, 0,
                     what + ": deflated data ends after " + std::to_string(got) + " of " +
                         std::to_string(e.size) + " bytes");
  }
  return out;
}

}  // namespace

std::vector<ZipEntry> read_zip_directory(const Input& zip, const std::string& file) {
  std::string scratch;
  const std::size_t size = zip.size();
  if (size < kEndRecordBytes) throw zip_error(file, size, "truncated .npz: no end record");
  const std::size_t tail_start = size - std::min(size, kEndRecordBytes + kMaxCommentBytes);
  const std::string_view tail = bytes_at(zip, tail_start, size - tail_start, scratch, file, "end");
  const std::size_t end_at = tail.rfind(kEmptyZipMagic);
  if (end_at == std::string_view::npos || tail.size() - end_at < kEndRecordBytes) {
    throw zip_error(file, size, "not a ZIP archive: no end of central directory record");
  }
  std::uint64_t count = little(tail, end_at + 10, 2);
  std::uint64_t dir_size = little(tail, end_at + 12, 4);
  std::uint64_t dir_at = little(tail, end_at + 16, 4);
  if ((count == 0xFFFF || dir_size == kMax32 || dir_at == kMax32) && end_at >= 20 &&
      tail.substr(end_at - 20, 4) == "PK\x06\x07") {  // ZIP64: the locator before the record
    const std::uint64_t record_at = little(tail, end_at - 20 + 8, 8);
    std::string s2;
    const std::string_view r = bytes_at(zip, record_at, 56, s2, file, "ZIP64 end record");
    if (r.substr(0, 4) != "PK\x06\x06") throw zip_error(file, record_at, "bad ZIP64 end record");
    count = little(r, 32, 8);
    dir_size = little(r, 40, 8);
    dir_at = little(r, 48, 8);
  }
  if (dir_at > size || dir_size > size - dir_at) {
    throw zip_error(file, tail_start + end_at, "the central directory lies past the end");
  }
  std::string dir_scratch;
  const std::string_view dir = bytes_at(zip, dir_at, static_cast<std::size_t>(dir_size),
                                        dir_scratch, file, "central directory");
  std::vector<ZipEntry> entries;
  std::size_t p = 0;
  for (std::uint64_t k = 0; k < count; ++k) {
    if (dir.size() - p < kCentralBytes || dir.substr(p, 4) != "PK\x01\x02") {
      throw zip_error(file, dir_at + p, "bad central directory entry " + std::to_string(k));
    }
    ZipEntry e;
    const std::uint64_t flags = little(dir, p + 8, 2);
    e.method = static_cast<std::uint16_t>(little(dir, p + 10, 2));
    e.compressed_size = little(dir, p + 20, 4);
    e.size = little(dir, p + 24, 4);
    const std::size_t name_len = little(dir, p + 28, 2), extra_len = little(dir, p + 30, 2),
                      comment_len = little(dir, p + 32, 2);
    e.header_offset = little(dir, p + 42, 4);
    if (dir.size() - p - kCentralBytes < name_len + extra_len + comment_len) {
      throw zip_error(file, dir_at + p, "central directory entry runs past its end");
    }
    e.name = std::string(dir.substr(p + kCentralBytes, name_len));
    // ZIP64 extra field: the sizes and offset that did not fit, in this order.
    const std::string_view extra = dir.substr(p + kCentralBytes + name_len, extra_len);
    for (std::size_t x = 0; x + 4 <= extra.size();) {
      const std::uint64_t id = little(extra, x, 2), len = little(extra, x + 2, 2);
      if (x + 4 + len > extra.size()) break;
      if (id == 1) {
        std::size_t f = x + 4;
        for (std::uint64_t* v : {&e.size, &e.compressed_size, &e.header_offset}) {
          if (*v == kMax32 && f + 8 <= x + 4 + len) {
            *v = little(extra, f, 8);
            f += 8;
          }
        }
      }
      x += 4 + len;
    }
    if ((flags & 1) != 0) throw zip_error(file, dir_at + p, "entry '" + e.name + "' is encrypted");
    entries.push_back(std::move(e));
    p += kCentralBytes + name_len + extra_len + comment_len;
  }
  return entries;
}

std::unique_ptr<Input> open_zip_entry(const Input& zip, const ZipEntry& e, const std::string& file,
                                      const std::string& what, std::size_t limit) {
  std::string scratch;
  const std::string_view local =
      bytes_at(zip, e.header_offset, kLocalBytes, scratch, file, "local header");
  if (local.substr(0, 4) != kZipMagic) throw zip_error(file, e.header_offset, "bad local header");
  const std::uint64_t data_at =
      e.header_offset + kLocalBytes + little(local, 26, 2) + little(local, 28, 2);
  if (data_at > zip.size() || e.compressed_size > zip.size() - data_at) {
    throw zip_error(file, e.header_offset, what + " runs past the end of the file");
  }
  if (e.method == 0) {
    if (e.size != e.compressed_size) {
      throw zip_error(file, e.header_offset, what + ": stored, yet its sizes differ");
    }
    return std::make_unique<WindowInput>(zip, static_cast<std::size_t>(data_at),
                                         static_cast<std::size_t>(e.size));
  }
  if (e.method != 8) {
    throw zip_error(
        file, e.header_offset,
        what + ": compression method " + std::to_string(e.method) + " (known: stored, deflated)");
  }
  // Deflate expands at most about 1032 times: a larger size is a lie.
  if (e.size / 1032 > e.compressed_size + 1) {
    throw zip_error(file, e.header_offset, what + ": the sizes in the directory are not credible");
  }
  return owned_memory_input(inflate_entry(zip, data_at, e, file, what, limit));
}

}  // namespace rotavg::io::detail
