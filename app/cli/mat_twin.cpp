#include "cli/mat_twin.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>
#include <string_view>

#include "cli/sibling_program.hpp"
#include "rotavg/core/io/sniff.hpp"

namespace rotavg::cli {
namespace {

// What the reader takes for a MAT-file (io::sniff: its 128-byte header, in
// both versions; v7.3 in the HDF5 user block). An argument that is not a
// regular file costs a stat, one that is a 128-byte read.
bool is_mat_header(const char* head, std::size_t size) {
  return io::sniff(std::string_view(head, size)) == io::FileKind::mat;
}

bool starts_as_mat_file(const char* path) {
  // Regular files only: opening a FIFO, a terminal or /dev/stdout to read
  // would wait for, or take, bytes that are not ours.
  struct stat st {};
  if (::stat(path, &st) != 0 || !S_ISREG(st.st_mode)) return false;
  std::FILE* f = std::fopen(path, "rb");
  if (!f) return false;
  char head[io::kMatHeaderBytes] = {};
  const std::size_t got = std::fread(head, 1, sizeof head, f);
  std::fclose(f);
  return is_mat_header(head, got);
}

// A FIFO named on the command line: opening it to look would take its bytes
// (or wait for a writer that has gone), so the twin reads every one.
bool is_fifo(const char* path) {
  struct stat st {};
  return ::stat(path, &st) == 0 && S_ISFIFO(st.st_mode);
}

// A pipe on standard input whose first bytes are a MAT-file's header: tee(2)
// copies them to a pipe of our own without taking them from standard input.
bool stdin_pipe_is_mat_file() {
  int probe[2];
  if (::pipe2(probe, O_CLOEXEC) != 0) return false;
  char head[io::kMatHeaderBytes] = {};
  ssize_t got = 0;
  for (;;) {
    const ssize_t n = ::tee(0, probe[1], sizeof head, 0);  // waits for the first bytes
    if (n <= 0) break;                                     // the end, or not a pipe
    got = ::read(probe[0], head, static_cast<std::size_t>(n));
    if (got >= ssize_t(sizeof head)) break;
    // Bytes that start no binary file: no need to wait for the rest of a header.
    if (got > 0 && io::sniff_bytes_needed(std::string_view(head, std::size_t(got))) == 0) break;
    pollfd p{0, POLLIN, 0};
    if (::poll(&p, 1, 0) == 1 && (p.revents & POLLHUP)) break;  // the writer is done
    ::usleep(1000);  // fewer bytes than the header so far: the writer is writing
  }
  ::close(probe[0]);
  ::close(probe[1]);
  return got > 0 && is_mat_header(head, static_cast<std::size_t>(got));
}

// Standard input redirected from a MAT-file (`rotavg average - < x.mat`):
// pread leaves its offset where it is; a pipe is looked at by tee.
bool stdin_is_mat_file() {
  struct stat st {};
  if (::fstat(0, &st) != 0) return false;
  if (S_ISFIFO(st.st_mode)) return stdin_pipe_is_mat_file();
  if (!S_ISREG(st.st_mode)) return false;
  char head[io::kMatHeaderBytes] = {};
  const ssize_t got = ::pread(0, head, sizeof head, 0);
  return got > 0 && is_mat_header(head, static_cast<std::size_t>(got));
}

}  // namespace

void run_twin_for_mat_files(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const bool mat = std::strcmp(argv[i], "-") == 0 ? stdin_is_mat_file()
                     : argv[i][0] == '-'            ? false
                                         : is_fifo(argv[i]) || starts_as_mat_file(argv[i]);
    if (!mat) continue;
    exec_sibling(kDynamicTwin, argv);
    return;
  }
}

}  // namespace rotavg::cli
