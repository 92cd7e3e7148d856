// The files a command reads as data (its input, an --expect results file, a
// --reference figure, a marker file): no output may replace one. Every
// OutputFile refuses a regular-file destination that is one of them, compared
// by device and inode after resolving links, so the rule holds for every
// writer at once. Terminals, pipes and devices are not regular files and are
// never protected.
#pragma once

#include <string>

namespace rotavg::io {

// Records `path` (as given; "-" is standard input) as read by this process;
// `role` names it in the refusal ("the input file", "the --expect file").
// A path that does not name an existing regular file is ignored: there is
// nothing there to lose. Thread-safe.
void protect_input(const std::string& path, const std::string& role);

// Forgets every protected input (the window, when it loads another file).
void clear_protected_inputs();

// The refusal for writing `target` (an existing regular file, reached from
// the output path as given), "" when it is no protected input: "is the input
// file data.csv (the output would replace it)".
std::string protected_input_conflict(const std::string& target);

}  // namespace rotavg::io
