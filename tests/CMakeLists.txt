# Each test area is a folder with its own CMakeLists.txt, listed here.
find_package(GTest REQUIRED)
include(${PROJECT_SOURCE_DIR}/cmake/rotavg_test.cmake)  # rotavg_add_test()
add_subdirectory(support)  # rotavg_test_support: TempDir, read_file, run_program
foreach(area bench bench_cli bench_gui bench_io bench_plot capture cli conversions core fuzz generators
     groups hostile install io markers output python render selection validation widgets)
  add_subdirectory(${area})
endforeach()
