// The top level of `rotavg`, shared by the two executables that make it up:
// `rotavg` (average, generate; no VTK) and `rotavg-render` (the render
// command, which `rotavg render` execs). Both print the same help, version
// and messages, with the same exit codes.
#pragma once

#include <CLI/CLI.hpp>

namespace rotavg::cli {

// rotavg's description, --version and footer; at most one command.
// "rotavg X.Y.Z", what `rotavg --version` prints.
std::string version_text();

void describe_app(CLI::App& app);

// Parses the command line and runs the command. Returns the exit code: 0 done,
// 2 bad usage or bad input (with a message on stderr), 1 internal error.
int run_app(CLI::App& app, int argc, char** argv);

}  // namespace rotavg::cli
