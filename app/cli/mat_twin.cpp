#include "cli/mat_twin.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <cstring>

#include "cli/sibling_program.hpp"

namespace rotavg::cli {
namespace {

// The MAT-file header's text: both versions begin with it (v7.3 in the HDF5
// user block). An argument that is not a regular file costs a stat, one that
// is a 19-byte read.
bool is_mat_header(const char* head) {
  return std::memcmp(head, "MATLAB ", 7) == 0 && std::memcmp(head + 10, " MAT-file", 9) == 0;
}

bool starts_as_mat_file(const char* path) {
  // Regular files only: opening a FIFO, a terminal or /dev/stdout to read
  // would wait for, or take, bytes that are not ours.
  struct stat st {};
  if (::stat(path, &st) != 0 || !S_ISREG(st.st_mode)) return false;
  std::FILE* f = std::fopen(path, "rb");
  if (!f) return false;
  char head[19] = {};
  const bool read = std::fread(head, 1, sizeof head, f) == sizeof head;
  std::fclose(f);
  return read && is_mat_header(head);
}

// Standard input redirected from a MAT-file (`rotavg average - < x.mat`):
// pread leaves its offset where it is; a pipe fails it and is read as text.
bool stdin_is_mat_file() {
  struct stat st {};
  if (::fstat(0, &st) != 0 || !S_ISREG(st.st_mode)) return false;
  char head[19] = {};
  return ::pread(0, head, sizeof head, 0) == ssize_t(sizeof head) && is_mat_header(head);
}

}  // namespace

void run_twin_for_mat_files(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const bool mat = std::strcmp(argv[i], "-") == 0 ? stdin_is_mat_file()
                     : argv[i][0] == '-'            ? false
                                                    : starts_as_mat_file(argv[i]);
    if (!mat) continue;
    exec_sibling(kDynamicTwin, argv);
    return;
  }
}

}  // namespace rotavg::cli
