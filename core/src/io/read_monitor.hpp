// Progress and cancellation of one read (io::ReadControl), shared by the
// threads that parse its parts.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>

#include "rotavg/core/io/read_rotations.hpp"

namespace rotavg::io::detail {

class Monitor {
 public:
  explicit Monitor(const ReadControl& control)
      : control_(control), caller_(std::this_thread::get_id()) {}

  void set_total(std::size_t bytes) { total_ = bytes; }

  // Throws ReadCancelled once the caller asked to stop.
  void check() const {
    if (control_.cancel != nullptr && control_.cancel->load(std::memory_order_relaxed)) {
      throw ReadCancelled();
    }
  }

  // `bytes` more of the input parsed (any thread); reports on the caller's
  // thread; throws ReadCancelled.
  void advance(std::size_t bytes) {
    done_.fetch_add(bytes, std::memory_order_relaxed);
    check();
    report();
  }

  bool wants_progress() const { return static_cast<bool>(control_.progress); }

  // Calls the progress callback when on the caller's thread.
  void report() const {
    if (!control_.progress || std::this_thread::get_id() != caller_) return;
    const std::size_t done = done_.load(std::memory_order_relaxed);
    control_.progress(total_ == 0 ? 0.0
                                  : static_cast<double>(std::min(done, total_)) /
                                        static_cast<double>(total_));
  }

  void finish() const {
    if (control_.progress) control_.progress(1.0);
  }

 private:
  const ReadControl& control_;
  std::thread::id caller_;
  std::size_t total_ = 0;
  std::atomic<std::size_t> done_{0};
};

}  // namespace rotavg::io::detail
