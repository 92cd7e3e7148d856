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

// The mode argument open() takes with O_CREAT or O_TMPFILE.
mode_t mode_of(int flags, va_list args) {
  return (flags & (O_CREAT | O_TMPFILE)) ? mode_t(va_arg(args, int)) : 0;
}

// libc's `name` (open or open64) on `path`, unless the path is blocked.
int open_or_block(const char* name, const char* path, int flags, mode_t mode) {
  if (wait_if_blocked(path)) {
    errno = EACCES;  // not EINTR: Qt retries an open that was interrupted
    return -1;
  }
  using OpenFn = int (*)(const char*, int, ...);
  return reinterpret_cast<OpenFn>(dlsym(RTLD_NEXT, name))(path, flags, mode);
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
  va_list args;
  va_start(args, flags);
  const mode_t mode = rotavg::test::mode_of(flags, args);
  va_end(args);
  return rotavg::test::open_or_block("open", path, flags, mode);
}

extern "C" int open64(const char* path, int flags, ...) {
  va_list args;
  va_start(args, flags);
  const mode_t mode = rotavg::test::mode_of(flags, args);
  va_end(args);
  return rotavg::test::open_or_block("open64", path, flags, mode);
}
