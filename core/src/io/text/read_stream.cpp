#include "io/text/read_stream.hpp"

#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <new>
#include <vector>

#include "io/binary_magic.hpp"
#include "io/text/read_text.hpp"
#include "rotavg/core/io/input_error.hpp"

namespace rotavg::io::detail {

std::optional<Diag> StreamChecker::check(std::string_view text, bool final) {
  if (checked_ == 0) {
    if (text.size() < 2 && !final) return std::nullopt;  // a byte order mark needs two
    if (text.substr(0, 2) == "\xFF\xFE" || text.substr(0, 2) == "\xFE\xFF") {
      return Diag{1, 1, "UTF-16 text: save it as UTF-8 (or ASCII)"};
    }
  }
  const char* begin = text.data();
  const char* from = begin + checked_;
  const char* end = begin + text.size();
  const char* cut = nullptr;
  const char* bad = find_binary_byte(from, end, final, &cut);
  const char* upto = bad != nullptr ? bad : cut != nullptr ? cut : end;
  // Lines up to the checked end; one over the limit ends the reading, ended or not.
  if (static_cast<std::size_t>(upto - begin) - line_start_ > kMaxLineBytes) {
    // Somewhere in the new bytes a line may be too long: look at each.
    for (const char* p = from; p < upto;) {
      const void* nl = std::memchr(p, '\n', static_cast<std::size_t>(upto - p));
      const char* line_end = nl ? static_cast<const char*>(nl) : upto;
      if (static_cast<std::size_t>(line_end - begin) - line_start_ > kMaxLineBytes) {
        checked_ = static_cast<std::size_t>(line_end - begin);
        return Diag{line_, kTooLongColumn, too_long_message()};
      }
      if (nl == nullptr) break;
      ++line_;
      line_start_ = static_cast<std::size_t>(line_end - begin) + 1;
      p = line_end + 1;
    }
  } else if (const std::size_t newlines = count_newlines(from, upto); newlines > 0) {
    line_ += static_cast<long>(newlines);
    const void* nl = memrchr(from, '\n', static_cast<std::size_t>(upto - from));
    line_start_ = static_cast<std::size_t>(static_cast<const char*>(nl) - begin) + 1;
  }
  checked_ = static_cast<std::size_t>(upto - begin);
  if (bad != nullptr) {
    Diag d = position_of(begin + line_start_, bad, line_);
    d.message = binary_message(bad);
    return d;
  }
  return std::nullopt;
}

namespace {

// Waits until `fd` has data (or its end), checking for cancellation every 0.1 s.
void wait_readable(int fd, const Monitor* monitor) {
  if (monitor == nullptr) return;
  for (;;) {
    monitor->check();
    pollfd p{fd, POLLIN, 0};
    const int r = ::poll(&p, 1, 100);
    if (r != 0 && !(r < 0 && errno == EINTR)) return;  // ready, hung up, or an error read reports
  }
}

}  // namespace

StreamText read_stream(int fd, const std::string& name, const Monitor* monitor) {
  StreamText out;
  StreamChecker checker;
  Sniff kind = Sniff::undecided;  // text is checked as it arrives, binary files read raw
  std::vector<char> chunk(std::size_t(1) << 16);
  for (;;) {
    wait_readable(fd, monitor);
    const ssize_t n = ::read(fd, chunk.data(), chunk.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      if (errno == EAGAIN) {  // a non-blocking descriptor: wait for it
        pollfd p{fd, POLLIN, 0};
        ::poll(&p, 1, 100);
        continue;
      }
      throw InputError(name, 0, 0, std::string("cannot read: ") + std::strerror(errno));
    }
    try {
      out.text.append(chunk.data(), static_cast<std::size_t>(n));
    } catch (const std::bad_alloc&) {
      throw InputError(
          name, 0, 0,
          "too large to hold in memory (" + std::to_string(out.text.size()) + " bytes read)");
    }
    if (kind == Sniff::undecided) {
      kind = sniff_binary(out.text, n == 0);
      out.binary = kind == Sniff::binary;
    }
    if (kind == Sniff::text) {
      out.problem = checker.check(out.text, n == 0);
      if (out.problem) {
        out.text.resize(checker.line_start());
        out.text.shrink_to_fit();
        return out;
      }
    }
    if (n == 0) return out;
  }
}

}  // namespace rotavg::io::detail
