# The plot's redraw (issue 12), headless through OSMesa: a Google Benchmark
# program, not a ctest (timings are read, not asserted).
if(NOT ROTAVG_BENCHMARKS OR NOT TARGET rotavg_render)
  return()
endif()
find_package(benchmark REQUIRED)
add_executable(bench_plot bench_plot.cpp)
# The plot's private headers (render/src) and tests/render's plot cases (rotavg_plot_cases).
target_include_directories(bench_plot PRIVATE ${PROJECT_SOURCE_DIR}/render/src)
# rotavg::render_osmesa first, as in every headless program.
target_link_libraries(bench_plot PRIVATE rotavg::render_osmesa rotavg::render rotavg_plot_cases
                                         benchmark::benchmark)
