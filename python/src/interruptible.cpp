#include "interruptible.hpp"

#include <pybind11/pybind11.h>

#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>

#include "rotavg/core/cancelled.hpp"

namespace py = pybind11;

namespace rotavg::python {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kCheckEvery = std::chrono::milliseconds(20);

// Python's signal handlers, run with the GIL held; true when one raised.
bool signal_raised() {
  py::gil_scoped_acquire gil;
  return PyErr_CheckSignals() != 0;
}

}  // namespace

void run_interruptible(bool watched,
                       const std::function<void(const std::atomic<bool>& cancel,
                                                const std::function<void()>& checkpoint)>& work) {
  std::atomic<bool> cancel{false};
  bool interrupted = false;
  std::exception_ptr failure;
  {
    py::gil_scoped_release release;
    if (!watched) {
      Clock::time_point next = Clock::now() + kCheckEvery;
      const std::function<void()> checkpoint = [&] {
        if (interrupted || Clock::now() < next) return;
        next = Clock::now() + kCheckEvery;
        if (signal_raised()) {
          interrupted = true;
          cancel = true;
        }
      };
      try {
        work(cancel, checkpoint);
      } catch (...) {
        failure = std::current_exception();
      }
    } else {
      std::mutex m;
      std::condition_variable done_cv;
      bool done = false;
      std::thread worker([&] {
        try {
          work(cancel, [] {});
        } catch (...) {
          failure = std::current_exception();
        }
        std::lock_guard<std::mutex> lock(m);
        done = true;
        done_cv.notify_one();
      });
      std::unique_lock<std::mutex> lock(m);
      while (!done_cv.wait_for(lock, kCheckEvery, [&] { return done; })) {
        if (interrupted) continue;
        lock.unlock();
        if (signal_raised()) {
          interrupted = true;
          cancel = true;
        }
        lock.lock();
      }
      lock.unlock();
      worker.join();
    }
  }
  if (interrupted) throw py::error_already_set();  // the KeyboardInterrupt, set by its handler
  if (failure) std::rethrow_exception(failure);
}

}  // namespace rotavg::python
