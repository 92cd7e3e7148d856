// A pipe fed by a thread, read through its /dev/fd path (so read_rotations
// sees a FIFO, as with `cmd | rotavg average -`).
#pragma once

#include <signal.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

namespace iotest {

class Pipe {
 public:
  // Writes `text` in pieces of `piece` bytes, then, when `hold`, keeps the
  // pipe open until stop(); `endless` repeats the text until the reader goes.
  explicit Pipe(std::string text, std::size_t piece = 4096, bool hold = false,
                bool endless = false) {
    ::signal(SIGPIPE, SIG_IGN);
    if (::pipe(fds_) != 0) return;
    writer_ = std::thread([this, text = std::move(text), piece, hold, endless] {
      do {
        for (std::size_t off = 0; off < text.size() && !stop_;) {
          const ssize_t n = ::write(fds_[1], text.data() + off, std::min(piece, text.size() - off));
          if (n <= 0) return close_writer();
          off += static_cast<std::size_t>(n);
        }
      } while (endless && !stop_);
      while (hold && !stop_) std::this_thread::sleep_for(std::chrono::milliseconds(5));
      close_writer();
    });
  }
  ~Pipe() { stop(); }
  Pipe(const Pipe&) = delete;
  Pipe& operator=(const Pipe&) = delete;

  std::string path() const { return "/dev/fd/" + std::to_string(fds_[0]); }
  // Ends the writer (once the reader is done with the pipe).
  void stop() {
    stop_ = true;
    if (fds_[0] >= 0) ::close(fds_[0]);  // a writer blocked on a full pipe gets EPIPE
    fds_[0] = -1;
    if (writer_.joinable()) writer_.join();
  }

 private:
  void close_writer() {
    if (fds_[1] >= 0) ::close(fds_[1]);
    fds_[1] = -1;
  }

  int fds_[2] = {-1, -1};
  std::atomic<bool> stop_{false};
  std::thread writer_;
};

}  // namespace iotest
