#include "io/read_input.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

#include "io/text/read_stream.hpp"
#include "io/text/read_text.hpp"
#include "rotavg/core/io/input_error.hpp"

namespace rotavg::io::detail {
namespace {

// Blocks this size fit in the second-level cache with room for the output.
constexpr std::size_t kBlockBytes = 256 * 1024;

class MemoryInput final : public Input {
 public:
  explicit MemoryInput(std::string_view text) : text_(text) {}
  explicit MemoryInput(std::string&& owned) : owned_(std::move(owned)), text_(owned_) {}

  std::size_t size() const override { return text_.size(); }
  std::string_view peek(std::size_t offset, std::size_t n, std::string&) const override {
    return offset < text_.size() ? text_.substr(offset, n) : std::string_view();
  }
  std::size_t parse(std::size_t begin, std::size_t end, long first_line, const Layout& layout,
                    ChunkOutput& out, Monitor* monitor) const override {
    if (monitor != nullptr) monitor->check();
    parse_rows(text_.data() + begin, text_.data() + end, first_line, layout, out);
    const std::size_t stop =
        out.stopped ? static_cast<std::size_t>(out.stopped - text_.data()) : end;
    if (monitor != nullptr) monitor->advance(stop - begin);
    return stop;
  }

 private:
  std::string owned_;
  std::string_view text_;
};

class FileInput final : public Input {
 public:
  FileInput(int fd, bool owned, std::size_t size, std::string name)
      : fd_(fd), owned_(owned), size_(size), name_(std::move(name)) {}
  ~FileInput() override {
    if (owned_) ::close(fd_);
  }
  FileInput(const FileInput&) = delete;
  FileInput& operator=(const FileInput&) = delete;

  std::size_t size() const override { return size_; }

  std::string_view peek(std::size_t offset, std::size_t n, std::string& scratch) const override {
    scratch.resize(offset < size_ ? std::min(n, size_ - offset) : 0);
    scratch.resize(read_at(&scratch[0], scratch.size(), offset));
    return scratch;
  }

  std::size_t parse(std::size_t begin, std::size_t end, long first_line, const Layout& layout,
                    ChunkOutput& out, Monitor* monitor) const override {
    // A block plus the longest line allowed carried over from the last one.
    std::vector<char> buffer(kBlockBytes + kMaxLineBytes + 2);
    std::size_t carry = 0;  // bytes of an incomplete line kept at the front
    std::size_t offset = begin;
    out.next_line = first_line;
    for (;;) {
      const std::size_t want = std::min(buffer.size() - carry, end - offset);
      const std::size_t got = read_at(buffer.data() + carry, want, offset);
      const std::size_t block_start = offset - carry;  // file offset of buffer[0]
      offset += got;
      const std::size_t have = carry + got;
      std::size_t upto = have;  // parse whole lines only, all at the end
      if (got > 0 && offset < end) {
        const char* nl = static_cast<const char*>(memrchr(buffer.data(), '\n', have));
        if (nl == nullptr) {
          if (have > kMaxLineBytes) {
            out.error = Diag{out.next_line, kTooLongColumn, too_long_message()};
            return end;
          }
          carry = have;
          continue;
        }
        upto = static_cast<std::size_t>(nl - buffer.data()) + 1;
      }
      parse_rows(buffer.data(), buffer.data() + upto, out.next_line, layout, out);
      if (out.error) return end;
      if (monitor != nullptr) monitor->advance(got);
      if (out.stopped) {
        const std::size_t at = block_start + static_cast<std::size_t>(out.stopped - buffer.data());
        out.stopped = nullptr;  // points into this buffer, which is going away
        return at;
      }
      if (upto == have && offset >= end) return end;
      if (got == 0) return end;  // the file shrank under us
      std::memmove(buffer.data(), buffer.data() + upto, have - upto);
      carry = have - upto;
    }
  }

 private:
  std::size_t read_at(char* dst, std::size_t n, std::size_t offset) const {
    std::size_t done = 0;
    while (done < n) {
      const ssize_t r = ::pread(fd_, dst + done, n - done, static_cast<off_t>(offset + done));
      if (r == 0) break;
      if (r < 0) {
        if (errno == EINTR) continue;
        throw InputError(name_, 0, 0, std::string("cannot read: ") + std::strerror(errno));
      }
      done += static_cast<std::size_t>(r);
    }
    return done;
  }

  int fd_;
  bool owned_;
  std::size_t size_;
  std::string name_;
};

}  // namespace

std::unique_ptr<Input> memory_input(std::string_view text) {
  return std::make_unique<MemoryInput>(text);
}

std::unique_ptr<Input> owned_memory_input(std::string&& bytes) {
  return std::make_unique<MemoryInput>(std::move(bytes));
}

OpenedInput open_input(const std::string& path, const std::string& name, const Monitor* monitor) {
  // /dev/stdin is read as the descriptor itself: opened anew, a FIFO whose
  // writer has already written everything and gone would wait for another.
  const bool std_in = path == "-" || path == "/dev/stdin";
  const int fd = std_in ? STDIN_FILENO : ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(name, 0, 0, std::string("cannot open: ") + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0 || S_ISDIR(st.st_mode)) {
    const std::string why = S_ISDIR(st.st_mode)
                                ? "is a directory, not a file"
                                : std::string("cannot read: ") + std::strerror(errno);
    if (!std_in) ::close(fd);
    throw InputError(name, 0, 0, why);
  }
  OpenedInput opened;
  // A regular file of size 0 may be one that the kernel makes up (/proc): read as a stream.
  if (S_ISREG(st.st_mode) && st.st_size > 0) {
    ::posix_fadvise(fd, 0, 0, POSIX_FADV_SEQUENTIAL);
    opened.input =
        std::make_unique<FileInput>(fd, !std_in, static_cast<std::size_t>(st.st_size), name);
    return opened;
  }
  StreamText stream;
  try {
    stream = read_stream(fd, name, monitor);
  } catch (...) {
    if (!std_in) ::close(fd);
    throw;
  }
  if (!std_in) ::close(fd);
  opened.input = std::make_unique<MemoryInput>(std::move(stream.text));
  opened.problem = std::move(stream.problem);
  opened.streamed = true;
  return opened;
}

}  // namespace rotavg::io::detail
