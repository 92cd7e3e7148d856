// The one output-file writer: atomic rename for files, written through for
// links, copied in place for FIFOs and character devices.
#include "rotavg/core/io/output_file.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cctype>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>

#include "rotavg/core/io/protected_inputs.hpp"
#include "rotavg/core/text.hpp"

namespace rotavg::io {
namespace {

std::atomic<unsigned> temp_counter{0};

[[noreturn]] void fail(const std::string& path, const std::string& what) {
  throw OutputError((path.empty() ? std::string("''") : path) + ": " + what);
}

std::string error_text(int err) { return std::strerror(err); }

std::string directory_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  if (slash == 0) return "/";
  return path.substr(0, slash);
}

std::string base_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

// The directory that will hold a new file or a temporary one for `target`.
// `path` (as given) names the error; `what` says whose directory it is.
void check_directory(const std::string& path, const std::string& target, const std::string& what) {
  const std::string dir = directory_of(target);
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0) {
    const int err = errno;
    if (err == ENOENT) fail(path, what + "directory " + dir + " does not exist");
    if (err == ENOTDIR) fail(path, what + dir + " is not a directory");
    fail(path, what + "directory " + dir + ": " + error_text(err));
  }
  if (!S_ISDIR(st.st_mode)) fail(path, what + dir + " is not a directory");
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    fail(path, what + "directory " + dir + " is not writable");
}

// What an output cannot be, as "a directory".
std::string refused_kind(mode_t mode) {
  const char* why = " (rotavg writes files, FIFOs and character devices)";
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISBLK(mode)) return std::string("a block device") + why;
  if (S_ISSOCK(mode)) return std::string("a socket") + why;
  return std::string("neither a file, a FIFO nor a character device");
}

struct Resolved {
  OutputKind kind = OutputKind::file;
  std::string target;  // the file to create or replace; for a stream, the path as given
  int mode = -1;       // permission bits of an existing file
  long long owner = -1, group = -1;
};

// An existing regular file `target` (maybe reached through links from `path`).
Resolved existing_file(const std::string& path, const std::string& target, const struct stat& st,
                       const std::string& what) {
  const std::string conflict = protected_input_conflict(target);
  if (!conflict.empty()) fail(path, conflict);
  if (::access(target.c_str(), W_OK) != 0) fail(path, what + "is not writable (" + target + ")");
  check_directory(path, target, what);
  Resolved r;
  r.target = target;
  r.mode = int(st.st_mode & 07777);
  r.owner = static_cast<long long>(st.st_uid);
  r.group = static_cast<long long>(st.st_gid);
  return r;
}

// Follows a dangling chain of links from `path` to the name it would create.
Resolved dangling_link(const std::string& path) {
  std::string current = path;
  for (int hop = 0; hop < 40; ++hop) {
    std::string buffer(PATH_MAX, '\0');
    const ssize_t n = ::readlink(current.c_str(), buffer.data(), buffer.size());
    if (n < 0) fail(path, "cannot follow the symbolic link " + current + ": " + error_text(errno));
    buffer.resize(std::size_t(n));
    const std::string next =
        !buffer.empty() && buffer[0] == '/' ? buffer : directory_of(current) + "/" + buffer;
    struct stat st {};
    if (::lstat(next.c_str(), &st) != 0) {
      const int err = errno;
      if (err != ENOENT) fail(path, "the link's target " + next + ": " + error_text(err));
      if (!next.empty() && next.back() == '/')
        fail(path, "the link's target " + next + " is not a file name");
      check_directory(path, next, "the link's target " + next + ": ");
      Resolved r;
      r.target = next;
      return r;
    }
    if (!S_ISLNK(st.st_mode)) fail(path, "the link's target " + next + " changed while resolving");
    current = next;
  }
  fail(path, "too many levels of symbolic links");
}

Resolved resolve(const std::string& path) {
  if (path.empty()) fail(path, "not a file name (empty)");
  if (path.back() == '/') fail(path, "not a file name (ends with '/')");
  struct stat st {};
  if (::lstat(path.c_str(), &st) != 0) {
    const int err = errno;
    if (err != ENOENT && err != ENOTDIR) fail(path, error_text(err));
    check_directory(path, path, "");
    Resolved created;  // a new file
    created.target = path;
    return created;
  }
  Resolved r;
  if (S_ISLNK(st.st_mode)) {
    struct stat final_st {};
    if (::stat(path.c_str(), &final_st) != 0) {
      const int err = errno;
      if (err == ENOENT) return dangling_link(path);
      if (err == ELOOP) fail(path, "too many levels of symbolic links");
      fail(path, "the link's target: " + error_text(err));
    }
    if (S_ISREG(final_st.st_mode)) {
      std::unique_ptr<char, decltype(&std::free)> real(::realpath(path.c_str(), nullptr),
                                                       &std::free);
      if (!real) fail(path, "cannot resolve the symbolic link: " + error_text(errno));
      return existing_file(path, real.get(), final_st, "the link's target ");
    }
    if (!S_ISFIFO(final_st.st_mode) && !S_ISCHR(final_st.st_mode))
      fail(path, "is a symbolic link to " + refused_kind(final_st.st_mode));
    st = final_st;
  }
  if (S_ISREG(st.st_mode)) return existing_file(path, path, st, "");
  if (S_ISFIFO(st.st_mode) || S_ISCHR(st.st_mode)) {
    if (::access(path.c_str(), W_OK) != 0) fail(path, "is not writable");
    r.kind = OutputKind::stream;
    r.target = path;
    return r;
  }
  fail(path, "is " + refused_kind(st.st_mode));
}

// Creates a fresh, empty file `prefix + N + suffix`; returns its name.
std::string create_temp(const std::string& path, const std::string& prefix,
                        const std::string& suffix) {
  for (int attempt = 0; attempt < 100; ++attempt) {
    const std::string name =
        prefix + std::to_string(::getpid()) + "-" + std::to_string(temp_counter++) + suffix;
    const int fd = ::open(name.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd >= 0) {
      ::close(fd);
      return name;
    }
    if (errno != EEXIST)
      fail(path,
           "cannot create a temporary file in " + directory_of(name) + ": " + error_text(errno));
  }
  fail(path, "cannot create a temporary file in " + directory_of(prefix));
}

// Blocks SIGPIPE in this thread while a FIFO is written, so a reader that
// goes away is an EPIPE error, not the death of the process.
class SigpipeBlocked {
 public:
  SigpipeBlocked() {
    sigemptyset(&pipe_);
    sigaddset(&pipe_, SIGPIPE);
    sigset_t pending;
    sigpending(&pending);
    was_pending_ = sigismember(&pending, SIGPIPE) == 1;
    pthread_sigmask(SIG_BLOCK, &pipe_, &old_);
  }
  ~SigpipeBlocked() {
    if (!was_pending_) {
      sigset_t pending;
      sigpending(&pending);
      if (sigismember(&pending, SIGPIPE) == 1) {
        const struct timespec none {};
        sigtimedwait(&pipe_, nullptr, &none);  // consume the one this write raised
      }
    }
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }
  SigpipeBlocked(const SigpipeBlocked&) = delete;
  SigpipeBlocked& operator=(const SigpipeBlocked&) = delete;

 private:
  sigset_t pipe_{}, old_{};
  bool was_pending_ = false;
};

// Writes all of `data` to `fd`; false with errno set on failure.
bool write_all(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += n;
    size -= std::size_t(n);
  }
  return true;
}

// Opens the FIFO or device `path` for writing. A FIFO without a reader is
// waited for (that is how pipes work), but after kReaderWait the wait is said
// on stderr, so a command that seems to hang tells why.
constexpr int kReaderWaitMs = 2000;

int open_stream(const std::string& path) {
  int waited_ms = 0;
  for (;;) {
    const int fd = ::open(path.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
    if (fd >= 0) {
      const int flags = ::fcntl(fd, F_GETFL);
      if (flags >= 0) (void)::fcntl(fd, F_SETFL, flags & ~O_NONBLOCK);  // blocking writes
      return fd;
    }
    if (errno == EINTR) continue;
    if (errno != ENXIO) return -1;  // ENXIO: a FIFO with no reader yet
    if (waited_ms == kReaderWaitMs)
      std::fprintf(stderr, "rotavg: waiting for a reader on FIFO %s (Ctrl-C to stop)\n",
                   path.c_str());
    ::usleep(20 * 1000);
    waited_ms += 20;
  }
}

// The temporary file is unlinked once open, so that Ctrl-C while a FIFO waits
// for its reader leaves nothing behind.
void copy_into(const std::string& path, const std::string& from) {
  const int in = ::open(from.c_str(), O_RDONLY | O_CLOEXEC);
  if (in < 0) fail(path, "cannot read the temporary file " + from + ": " + error_text(errno));
  ::unlink(from.c_str());
  const int out = open_stream(path);
  if (out < 0) {
    const int err = errno;
    ::close(in);
    fail(path, "cannot open for writing: " + error_text(err));
  }
  SigpipeBlocked quiet;
  std::string buffer(1 << 16, '\0');
  int err = 0;
  for (;;) {
    const ssize_t n = ::read(in, buffer.data(), buffer.size());
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      err = errno;
      break;
    }
    if (n == 0) break;
    if (!write_all(out, buffer.data(), std::size_t(n))) {
      err = errno;
      break;
    }
  }
  ::close(in);
  if (::close(out) != 0 && err == 0 && errno != EINTR) err = errno;
  if (err == EPIPE)
    fail(path, "the reader closed the pipe before the end (" + error_text(err) + ")");
  if (err != 0) fail(path, "write failed: " + error_text(err));
}

}  // namespace

OutputKind check_output_path(const std::string& path) { return resolve(path).kind; }

OutputFile::OutputFile(std::string path, const std::string& temp_suffix) : path_(std::move(path)) {
  const Resolved r = resolve(path_);
  kind_ = r.kind;
  target_ = r.target;
  mode_ = r.mode;
  owner_ = r.owner;
  group_ = r.group;
  if (kind_ == OutputKind::file) {
    // Next to the file, so that rename() is atomic; hidden, and short enough
    // for NAME_MAX whatever the file's name.
    const std::string dir = directory_of(target_);
    const std::string base = base_of(target_).substr(0, 120);
    temp_ = create_temp(path_, (dir == "/" ? "/" : dir + "/") + "." + base + ".tmp-", temp_suffix);
  } else {
    std::error_code ec;
    const std::filesystem::path tmp = std::filesystem::temp_directory_path(ec);
    if (ec) fail(path_, "no temporary directory for the content: " + ec.message());
    temp_ = create_temp(path_, (tmp / "rotavg-output-").string(), temp_suffix);
  }
}

OutputFile::~OutputFile() {
  if (!done_) ::unlink(temp_.c_str());
}

void OutputFile::commit() {
  if (done_) fail(path_, "committed twice");
  done_ = true;
  if (kind_ == OutputKind::stream) {
    try {
      copy_into(path_, temp_);
    } catch (...) {
      ::unlink(temp_.c_str());
      throw;
    }
    ::unlink(temp_.c_str());
    return;
  }
  int err = 0;
  const int fd = ::open(temp_.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0 || ::fsync(fd) != 0) err = errno;
  if (fd >= 0) ::close(fd);
  if (err == 0 && owner_ >= 0) {
    struct stat st {};
    if (::stat(temp_.c_str(), &st) == 0 && (static_cast<long long>(st.st_uid) != owner_ ||
                                            static_cast<long long>(st.st_gid) != group_))
      (void)::chown(temp_.c_str(), uid_t(owner_), gid_t(group_));  // only where allowed
  }
  if (err == 0 && mode_ >= 0 && ::chmod(temp_.c_str(), mode_t(mode_)) != 0) err = errno;
  if (err == 0 && std::rename(temp_.c_str(), target_.c_str()) != 0) err = errno;
  if (err != 0) {
    ::unlink(temp_.c_str());
    fail(path_, "cannot write: " + error_text(err));
  }
}

std::string file_extension(const std::string& path) {
  const std::string name = base_of(path);
  const std::size_t dot = name.find_last_of('.');
  if (dot == std::string::npos) return {};
  return lower_ascii(name.substr(dot + 1));
}

void write_output_file(const std::string& path, std::string_view bytes) {
  OutputFile out(path);
  const int fd = ::open(out.temp_path().c_str(), O_WRONLY | O_TRUNC | O_CLOEXEC);
  if (fd < 0) fail(path, "cannot write: " + error_text(errno));
  const bool ok = write_all(fd, bytes.data(), bytes.size());
  int err = ok ? 0 : errno;
  if (::close(fd) != 0 && err == 0) err = errno;
  if (err != 0) fail(path, "write failed: " + error_text(err));
  out.commit();
}

}  // namespace rotavg::io
