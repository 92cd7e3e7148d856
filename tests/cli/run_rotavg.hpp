// Runs the built `rotavg` binary (path from ROTAVG_EXE) in a child process and captures
// its stdout, stderr and exit code, so the tests see exactly what a user sees. The
// runner, TempDir and read_file are tests/support's.
#pragma once

#include <string>
#include <vector>

#include "test_support/read_file.hpp"
#include "test_support/run_program.hpp"
#include "test_support/temp_dir.hpp"

namespace rotavg::cli_test {

using test_support::read_file;
using test_support::RunOptions;
using test_support::RunResult;
using test_support::TempDir;

// Runs `rotavg ARGS...`; standard input is the file `stdin_path` (or /dev/null when empty).
// Standard output goes to `stdout_path` when given (then RunResult::out stays empty).
inline RunResult run_rotavg(const std::vector<std::string>& args,
                            const std::string& stdin_path = "",
                            const std::string& stdout_path = "") {
  return test_support::run_program(ROTAVG_EXE, args,
                                   RunOptions().with_stdin(stdin_path).with_stdout(stdout_path));
}
// The same for any program `exe`, with `env` (NAME=VALUE) over the inherited environment.
inline RunResult run_program(const std::string& exe, const std::vector<std::string>& args,
                             const std::vector<std::string>& env = {}) {
  RunOptions options;
  options.env = env;
  return test_support::run_program(exe, args, options);
}

inline std::string dataset(const std::string& name) {  // resources/datasets/NAME
  return std::string(ROTAVG_DATASETS) + "/" + name;
}

}  // namespace rotavg::cli_test
