# Google Benchmark of the data set reader on a generated 10^6-row quat-wxyz CSV
# (82 MB, 17 significant digits); reports the peak resident memory too.
#   build/tests/bench_io/bench_read_rotations [--benchmark_min_time=2]
if(ROTAVG_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_read_rotations bench_read_rotations.cpp)
  target_link_libraries(bench_read_rotations PRIVATE rotavg::core rotavg_test_support
                                               benchmark::benchmark)
endif()
