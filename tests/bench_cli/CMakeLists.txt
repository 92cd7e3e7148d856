# Google Benchmark of the command line's start-up: the whole process (fork,
# exec, wait) of the built `rotavg` for --version and `average` of a 3-row
# file, and `render --help` (rotavg execs rotavg-render).
#   build/tests/bench_cli/bench_cli_startup
if(ROTAVG_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_cli_startup bench_cli_startup.cpp)
  target_link_libraries(bench_cli_startup PRIVATE rotavg_test_support benchmark::benchmark)
  target_compile_definitions(bench_cli_startup PRIVATE ROTAVG_EXE="$<TARGET_FILE:rotavg>")
  add_dependencies(bench_cli_startup rotavg)
  if(TARGET rotavg-render)
    target_compile_definitions(bench_cli_startup PRIVATE ROTAVG_HAVE_RENDER=1)
    add_dependencies(bench_cli_startup rotavg-render)
  endif()
endif()
