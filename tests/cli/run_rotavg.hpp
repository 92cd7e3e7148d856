// Runs the built `rotavg` binary (path from ROTAVG_EXE) in a child process and captures
// its stdout, stderr and exit code, so the tests see exactly what a user sees.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace rotavg::cli_test {

struct RunResult {
  int exit_code = -1;  // -1: killed by a signal (a crash)
  int signal = 0;      // the signal when exit_code is -1
  std::string out;
  std::string err;
};

// Runs `rotavg ARGS...`; standard input is the file `stdin_path` (or /dev/null when empty).
// Standard output goes to `stdout_path` when given (then RunResult::out stays empty).
RunResult run_rotavg(const std::vector<std::string>& args, const std::string& stdin_path = "",
                     const std::string& stdout_path = "");
// The same for any program `exe`, with `env` (NAME=VALUE) before the inherited environment.
RunResult run_program(const std::string& exe, const std::vector<std::string>& args,
                      const std::vector<std::string>& env = {}, const std::string& stdin_path = "",
                      const std::string& stdout_path = "");

// A fresh directory under the system temp dir, removed with the object.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  // Writes `bytes` to a file `name` in the directory and returns its path.
  std::string write(const std::string& name, const std::string& bytes) const;

 private:
  std::filesystem::path path_;
};

std::string dataset(const std::string& name);  // resources/datasets/NAME
std::string read_file(const std::string& path);

}  // namespace rotavg::cli_test
