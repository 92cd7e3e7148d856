// How long a user waits for `rotavg`: the whole process, spawn (fork + exec) + wait,
// with its output to /dev/null. The goals (issue 9), on a quiet machine:
//   rotavg --version                   under 5 ms
//   rotavg average three-rows.csv      under 15 ms (all seven methods)
// (measured: README, "Speed"). `rotavg` loads no VTK, GL or OSMesa: `rotavg
// render` execs rotavg-render, the one executable that links them (render
// --help shows the price of that: two execs and some 80 libraries). Wall time is what counts;
// child_cpu_ms is the child's own user + system time (less hurt by a busy
// machine).
//   build/tests/bench_cli/bench_cli_startup [benchmark flags] [ROTAVG]
// times ROTAVG instead of the built rotavg (an installed one, an older build).
#include <benchmark/benchmark.h>
#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "test_support/temp_dir.hpp"

extern char** environ;

namespace {

std::string rotavg_exe = ROTAVG_EXE;

// A temporary three-row data set, removed at exit.
struct ThreeRows {
  rotavg::test_support::TempDir dir{"bench-cli"};
  std::string path =
      dir.write("three.csv", "qw,qx,qy,qz\n1,0,0,0\n0.9,0.1,0.3,0.3\n0.8,0.2,0.4,0.4\n");
};

double seconds(const timeval& t) { return static_cast<double>(t.tv_sec) + 1e-6 * t.tv_usec; }

// Runs `rotavg ARGS` to its end; returns the child's CPU seconds. Fails the
// benchmark unless it exits with 0.
double run_rotavg(benchmark::State& state, const std::vector<std::string>& args) {
  std::vector<std::string> storage{rotavg_exe};
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : storage) argv.push_back(a.data());
  argv.push_back(nullptr);
  // posix_spawn: fork + exec without copying this process's page tables, so
  // what is timed is rotavg's own start, run and exit.
  posix_spawn_file_actions_t io;
  posix_spawn_file_actions_init(&io);
  for (int fd : {0, 1, 2})
    posix_spawn_file_actions_addopen(&io, fd, "/dev/null", fd == 0 ? O_RDONLY : O_WRONLY, 0);
  pid_t pid = -1;
  const int spawned = ::posix_spawn(&pid, rotavg_exe.c_str(), &io, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&io);
  int status = 0;
  rusage usage{};
  if (spawned != 0 || ::wait4(pid, &status, 0, &usage) != pid || !WIFEXITED(status) ||
      WEXITSTATUS(status) != 0) {
    state.SkipWithError("rotavg did not run to exit code 0");
    return 0;
  }
  return seconds(usage.ru_utime) + seconds(usage.ru_stime);
}

void run_each(benchmark::State& state, const std::vector<std::string>& args) {
  double cpu = 0;
  for (auto _ : state) cpu += run_rotavg(state, args);
  state.counters["child_cpu_ms"] =
      benchmark::Counter(1e3 * cpu / static_cast<double>(state.iterations()));
}

void BM_version(benchmark::State& state) { run_each(state, {"--version"}); }

void BM_average_three_rows(benchmark::State& state) {
  static const ThreeRows data;
  run_each(state, {"average", data.path});
}

#ifdef ROTAVG_HAVE_RENDER
void BM_render_help(benchmark::State& state) { run_each(state, {"render", "--help"}); }
#endif

double min_of(const std::vector<double>& v) {
  double m = v.empty() ? 0 : v[0];
  for (double x : v) m = x < m ? x : m;
  return m;
}

// The minimum over repetitions as well: the run least disturbed by the rest
// of the machine.
#define ROTAVG_STARTUP_BENCHMARK(fn)  \
  BENCHMARK(fn)                       \
      ->Unit(benchmark::kMillisecond) \
      ->UseRealTime()                 \
      ->MinTime(0.5)                  \
      ->Repetitions(5)                \
      ->ReportAggregatesOnly(true)    \
      ->ComputeStatistics("min", min_of)

ROTAVG_STARTUP_BENCHMARK(BM_version);
ROTAVG_STARTUP_BENCHMARK(BM_average_three_rows);
#ifdef ROTAVG_HAVE_RENDER
ROTAVG_STARTUP_BENCHMARK(BM_render_help);
#endif

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (argc > 2 || (argc == 2 && argv[1][0] == '-')) {
    std::fprintf(stderr, "usage: %s [benchmark flags] [ROTAVG]\n", argv[0]);
    return 2;
  }
  if (argc == 2) rotavg_exe = argv[1];
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
