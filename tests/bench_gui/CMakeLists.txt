# The desktop app's speed goals (issue 10), as a Google Benchmark program that
# drives the real window on an X display (run it under xvfb-run, as the GUI
# tests: run-with-display.sh). Not a ctest: timings are read, not asserted.
if(NOT ROTAVG_BENCHMARKS OR NOT TARGET rotavg_widgets)
  return()
endif()
find_package(benchmark REQUIRED)
find_package(Qt6 REQUIRED COMPONENTS Test)
add_executable(bench_gui_view bench_gui_view.cpp)
# tests/widgets' helpers (rotavg_gui_test_util), which report through gtest.
target_link_libraries(bench_gui_view PRIVATE rotavg_gui_test_util benchmark::benchmark)
# Recomputing every method for a new subset of 10^5 samples (issue 12: 150 ms):
# the active subset's job, without a window.
add_executable(bench_subset bench_subset.cpp)
target_link_libraries(bench_subset PRIVATE rotavg::widgets benchmark::benchmark)
