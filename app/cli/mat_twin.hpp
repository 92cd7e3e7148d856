// MAT-files from the statically linked rotavg. libmatio is loaded with dlopen
// on first use (core/src/io/arrays/matio_library.hpp), which needs the dynamic
// loader that a static program lacks; so this rotavg hands a command that
// names a MAT-file to `rotavg-dynamic`, the same program linked dynamically.
#pragma once

namespace rotavg::cli {

constexpr const char* kDynamicTwin = "rotavg-dynamic";

// When an argument names an existing file that starts as a MAT-file does
// (io::sniff's FileKind::mat: the reader's test), or names a FIFO, or is
// "-" with standard input redirected from one or a pipe that starts as one,
// replaces this process with
// the twin; returns when there is none or the twin is missing (reading the
// file then fails with the reader's message).
void run_twin_for_mat_files(int argc, char** argv);

}  // namespace rotavg::cli
