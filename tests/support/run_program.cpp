#include "test_support/run_program.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <thread>

#include "test_support/read_file.hpp"
#include "test_support/temp_dir.hpp"

extern char** environ;

namespace rotavg::test_support {

namespace {

std::string name_of(const std::string& name_value) {
  return name_value.substr(0, name_value.find('='));
}

// A pipe whose read end a thread drains into `text` until every writer is gone.
struct Drain {
  int write_end = -1;
  std::string text;
  std::thread reader;

  Drain() {
    int fds[2];
    if (::pipe2(fds, O_CLOEXEC) != 0) throw std::runtime_error("pipe failed");
    write_end = fds[1];
    reader = std::thread([this, fd = fds[0]] {
      char buf[65536];
      for (;;) {
        const ssize_t n = ::read(fd, buf, sizeof buf);
        if (n > 0) {
          text.append(buf, static_cast<std::size_t>(n));
        } else if (n == 0 || errno != EINTR) {
          break;
        }
      }
      ::close(fd);
    });
  }
  void close_write_end() {
    if (write_end >= 0) ::close(write_end);
    write_end = -1;
  }
  std::string finish() {
    close_write_end();
    if (reader.joinable()) reader.join();
    return std::move(text);
  }
  ~Drain() { finish(); }
};

}  // namespace

// Where the captured output goes: two files in a directory of its own, or pipes.
struct Child::Capture {
  TempDir dir{"run"};
  std::string out = dir.path("stdout");
  std::string err = dir.path("stderr");
  std::unique_ptr<Drain> out_pipe, err_pipe;
};

Child::Child(const std::string& exe, const std::vector<std::string>& args,
             const RunOptions& options)
    : capture_(std::make_unique<Capture>()), options_(options) {
  const std::string in_path = options.stdin_path.empty() ? "/dev/null" : options.stdin_path;
  const bool capture_out = options.stdout_path.empty();
  const bool capture_err = !options.stderr_to_stdout;

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, in_path.c_str(), O_RDONLY, 0);
  if (options.pipes && capture_out) {
    capture_->out_pipe = std::make_unique<Drain>();
    posix_spawn_file_actions_adddup2(&actions, capture_->out_pipe->write_end, 1);
  } else {
    const std::string& out_path = capture_out ? capture_->out : options.stdout_path;
    posix_spawn_file_actions_addopen(&actions, 1, out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                     0644);
  }
  if (!capture_err) {
    posix_spawn_file_actions_adddup2(&actions, 1, 2);
  } else if (options.pipes) {
    capture_->err_pipe = std::make_unique<Drain>();
    posix_spawn_file_actions_adddup2(&actions, capture_->err_pipe->write_end, 2);
  } else {
    posix_spawn_file_actions_addopen(&actions, 2, capture_->err.c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
  }

  std::vector<std::string> argv_storage{exe};
  argv_storage.insert(argv_storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_storage) argv.push_back(a.data());
  argv.push_back(nullptr);

  // The given settings, then the inherited ones they neither set nor drop.
  std::vector<std::string> dropped = options.unset;
  for (const std::string& e : options.env) dropped.push_back(name_of(e));
  std::vector<std::string> env_storage(options.env);
  for (char** e = environ; *e; ++e) {
    if (std::find(dropped.begin(), dropped.end(), name_of(*e)) == dropped.end())
      env_storage.emplace_back(*e);
  }
  std::vector<char*> envp;
  for (std::string& e : env_storage) envp.push_back(e.data());
  envp.push_back(nullptr);

  const int rc = posix_spawn(&pid_, exe.c_str(), &actions, nullptr, argv.data(), envp.data());
  posix_spawn_file_actions_destroy(&actions);
  // The child holds the pipes' write ends now: ours go, so that its end is the end of file.
  if (capture_->out_pipe) capture_->out_pipe->close_write_end();
  if (capture_->err_pipe) capture_->err_pipe->close_write_end();
  if (rc != 0) {
    pid_ = -1;
    throw std::runtime_error("cannot run " + exe + ": " + std::strerror(rc));
  }
}

Child::~Child() {
  if (pid_ > 0 && !reaped_) {
    ::kill(pid_, SIGKILL);
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
  }
}

std::string Child::err_so_far() const {
  return options_.stderr_to_stdout || options_.pipes ? std::string() : read_file(capture_->err);
}

void Child::kill(int signal) {
  if (pid_ > 0 && !reaped_) ::kill(pid_, signal);
}

RunResult Child::wait() {
  if (reaped_) throw std::logic_error("Child::wait called twice");
  RunResult r;
  int status = 0;
  const auto wait_blocking = [&] {
    while (::waitpid(pid_, &status, 0) < 0) {
      if (errno != EINTR) throw std::runtime_error("waitpid failed");
    }
  };
  if (options_.timeout.count() > 0) {
    const auto deadline = std::chrono::steady_clock::now() + options_.timeout;
    for (;;) {
      const pid_t got = ::waitpid(pid_, &status, WNOHANG);
      if (got == pid_) break;
      if (got < 0 && errno != EINTR) throw std::runtime_error("waitpid failed");
      if (std::chrono::steady_clock::now() >= deadline) {
        ::kill(pid_, SIGKILL);
        r.timed_out = true;
        wait_blocking();
        break;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
  } else {
    wait_blocking();
  }
  reaped_ = true;
  if (WIFEXITED(status) && !r.timed_out) r.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) r.signal = WTERMSIG(status);
  if (capture_->out_pipe)
    r.out = capture_->out_pipe->finish();
  else if (options_.stdout_path.empty())
    r.out = read_file(capture_->out);
  if (capture_->err_pipe)
    r.err = capture_->err_pipe->finish();
  else if (!options_.stderr_to_stdout)
    r.err = read_file(capture_->err);
  return r;
}

RunResult run_program(const std::string& exe, const std::vector<std::string>& args,
                      const RunOptions& options) {
  return Child(exe, args, options).wait();
}

RunResult run_shell(const std::string& command, const RunOptions& options) {
  return run_program("/bin/sh", {"-c", command}, options);
}

}  // namespace rotavg::test_support
