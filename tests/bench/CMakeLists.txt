# Google Benchmark programs: speed goals live here, not in timed unit tests.
if(ROTAVG_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(bench_methods bench_methods.cpp)
  target_link_libraries(bench_methods PRIVATE rotavg::core benchmark::benchmark)
endif()
if(ROTAVG_BENCHMARKS)
  # Marker captures: rigid fits and the C3D reader (issue 13).
  add_executable(bench_markers bench_markers.cpp)
  target_link_libraries(bench_markers PRIVATE rotavg::core benchmark::benchmark)
endif()
if(ROTAVG_BENCHMARKS)
  # Confidence regions: 1000 bootstrap replicates on the pendulum (issue 11).
  add_executable(bench_confidence bench_confidence.cpp)
  target_link_libraries(bench_confidence PRIVATE rotavg::core benchmark::benchmark)
endif()
if(ROTAVG_BENCHMARKS)
  # The C++ side of tools/bench-python.py: averaging an array in memory (issue 28).
  add_executable(bench_memory_average bench_memory_average.cpp)
  target_link_libraries(bench_memory_average PRIVATE rotavg::core)
endif()
