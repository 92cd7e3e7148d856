# Each test area is a folder with its own CMakeLists.txt, listed here.
find_package(GTest REQUIRED)
include(GoogleTest)
foreach(area bench bench_cli bench_gui bench_io bench_plot cli conversions core fuzz generators
     hostile install io markers output render selection validation widgets)
  add_subdirectory(${area})
endforeach()
