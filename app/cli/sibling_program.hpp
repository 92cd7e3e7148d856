// Running another rotavg executable in this process's place: rotavg-render
// (render_launcher.cpp) and, from the statically linked rotavg, its dynamic
// twin (mat_twin.cpp). They are found next to this executable (the build
// tree, an install into bin/) or in ../libexec/rotavg/ (an install that keeps
// them off PATH).
#pragma once

#include <string>
#include <vector>

namespace rotavg::cli {

std::vector<std::string> sibling_candidates(const char* argv0, const std::string& name);

// Replaces this process with the first candidate that exists, with `argv`.
// Returns only when none could be run, with the reason ("" when none exists).
std::string exec_sibling(const std::string& name, char** argv);

}  // namespace rotavg::cli
