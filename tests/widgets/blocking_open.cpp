#include "blocking_open.hpp"

#include <dlfcn.h>
#include <fcntl.h>

#include <cerrno>
#include <chrono>
#include <condition_variable>
#include <cstdarg>
#include <mutex>
#include <set>

namespace rotavg::test {
namespace {
std::mutex mutex;
std::condition_variable released;
std::set<std::string>* paths = nullptr;  // under mutex; a pointer: opens may precede main
int attempts = 0;
bool release_all = false;

// True when the open of `path` was blocked (and has now been let go).
bool wait_if_blocked(const char* path) {
  std::unique_lock<std::mutex> lock(mutex);
  if (!paths || !path || paths->count(path) == 0) return false;
  ++attempts;
  // A limit, so that a regression fails the test instead of hanging it: after
  // one open has waited 5 s, the others fail at once.
  if (!released.wait_for(lock, std::chrono::seconds(5), [] { return release_all; }))
    release_all = true;
  return true;
}

using OpenFn = int (*)(const char*, int, ...);
OpenFn next(const char* name) { return reinterpret_cast<OpenFn>(dlsym(RTLD_NEXT, name)); }

int forward(OpenFn real, const char* path, int flags, va_list args) {
  mode_t mode = 0;
  if (flags & (O_CREAT | O_TMPFILE)) mode = va_arg(args, mode_t);
  if (wait_if_blocked(path)) {
    errno = EACCES;  // not EINTR: Qt retries an open that was interrupted
    return -1;
  }
  return real(path, flags, mode);
}
}  // namespace

void block_opens_of(const std::string& path) {
  std::lock_guard<std::mutex> lock(mutex);
  if (!paths) paths = new std::set<std::string>;
  paths->insert(path);
  release_all = false;
}

void release_blocking_opens() {
  {
    std::lock_guard<std::mutex> lock(mutex);
    release_all = true;
    if (paths) paths->clear();
  }
  released.notify_all();
}

int blocked_open_count() {
  std::lock_guard<std::mutex> lock(mutex);
  return attempts;
}

}  // namespace rotavg::test

extern "C" int open(const char* path, int flags, ...) {
  static const auto real = rotavg::test::next("open");
  va_list args;
  va_start(args, flags);
  const int fd = rotavg::test::forward(real, path, flags, args);
  va_end(args);
  return fd;
}

extern "C" int open64(const char* path, int flags, ...) {
  static const auto real = rotavg::test::next("open64");
  va_list args;
  va_start(args, flags);
  const int fd = rotavg::test::forward(real, path, flags, args);
  va_end(args);
  return fd;
}
