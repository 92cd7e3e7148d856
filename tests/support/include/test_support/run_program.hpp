// The tests' one child-process runner: a program started with posix_spawn (no
// shell unless run_shell is asked for). Its standard output and error go to
// files (no pipe to fill up and deadlock), read back when it has ended; with
// RunOptions::pipes they go through pipes drained by threads instead, for a
// child that must see a pipe (as under popen or QProcess).
#pragma once

#include <sys/types.h>

#include <chrono>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace rotavg::test_support {

struct RunResult {
  int exit_code = -1;      // -1: killed by a signal (a crash) or timed out
  int signal = 0;          // the signal when exit_code is -1
  bool timed_out = false;  // RunOptions::timeout passed: the child was killed (SIGKILL)
  std::string out;         // standard output, unless RunOptions::stdout_path was given
  std::string err;         // standard error, unless RunOptions::stderr_to_stdout
};

struct RunOptions {
  std::vector<std::string> env;          // NAME=VALUE, over the inherited environment
  std::vector<std::string> unset;        // names dropped from the inherited environment
  std::string stdin_path;                // standard input; empty: /dev/null
  std::string stdout_path;               // standard output to this file; empty: RunResult::out
  bool stderr_to_stdout = false;         // 2>&1: standard error goes where standard output goes
  bool pipes = false;                    // what is captured goes through pipes, not files
  std::chrono::milliseconds timeout{0};  // 0: wait as long as it takes

  RunOptions& with_env(std::string name_value) {
    env.push_back(std::move(name_value));
    return *this;
  }
  RunOptions& without_env(std::string name) {
    unset.push_back(std::move(name));
    return *this;
  }
  RunOptions& with_stdin(std::string path) {
    stdin_path = std::move(path);
    return *this;
  }
  RunOptions& with_stdout(std::string path) {
    stdout_path = std::move(path);
    return *this;
  }
  RunOptions& merge_stderr() {
    stderr_to_stdout = true;
    return *this;
  }
  RunOptions& through_pipes() {
    pipes = true;
    return *this;
  }
  RunOptions& with_timeout(std::chrono::milliseconds t) {
    timeout = t;
    return *this;
  }
};

// A running child. The destructor kills (SIGKILL) and reaps a child not waited for.
class Child {
 public:
  Child(const std::string& exe, const std::vector<std::string>& args,
        const RunOptions& options = {});
  ~Child();
  Child(const Child&) = delete;
  Child& operator=(const Child&) = delete;

  pid_t pid() const { return pid_; }
  // What the child has written to standard error so far (files only; empty otherwise).
  std::string err_so_far() const;
  void kill(int signal);
  // Waits for the end (or the timeout), then collects the output.
  RunResult wait();

 private:
  struct Capture;
  std::unique_ptr<Capture> capture_;
  RunOptions options_;
  pid_t pid_ = -1;
  bool reaped_ = false;
};

// Runs `exe ARGS...` to its end.
RunResult run_program(const std::string& exe, const std::vector<std::string>& args,
                      const RunOptions& options = {});
// Runs `/bin/sh -c COMMAND`: for pipelines and redirections the test spells as a shell line.
RunResult run_shell(const std::string& command, const RunOptions& options = {});

}  // namespace rotavg::test_support
