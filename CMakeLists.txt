cmake_minimum_required(VERSION 3.20)
# C is required: Debian's VTK config fails on VTK::mpi with CXX alone.
project(rotavg VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ROTAVG_RENDER "Build rotavg::render (VTK, OSMesa)" ON)
option(ROTAVG_GUI "Build rotavg::widgets and rotavg-gui (Qt6)" ON)
option(ROTAVG_TESTS "Build the GoogleTest suites" ON)
option(ROTAVG_BENCHMARKS "Build the Google Benchmark programs" ON)
option(ROTAVG_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(ROTAVG_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

add_compile_options(-Wall -Wextra)
# ccache, when present, with paths relative to the source tree so that clones
# and worktrees share hits.
find_program(ROTAVG_CCACHE ccache)
if(ROTAVG_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_C_COMPILER_LAUNCHER ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}
      ${ROTAVG_CCACHE})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CMAKE_C_COMPILER_LAUNCHER})
endif()
if(ROTAVG_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenMP REQUIRED COMPONENTS CXX)
# FindOpenMP names libgomp.so by its path, which the static link of `rotavg`
# (app/CMakeLists.txt) cannot take; GCC's driver flag links libgomp.so, or
# libgomp.a under -static.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_property(TARGET OpenMP::OpenMP_CXX PROPERTY INTERFACE_LINK_LIBRARIES "")
  set_property(TARGET OpenMP::OpenMP_CXX PROPERTY INTERFACE_LINK_OPTIONS -fopenmp)
endif()
find_package(nlohmann_json 3 REQUIRED)
find_package(FastFloat REQUIRED)
find_package(CLI11 REQUIRED)
# MAT-files (v5 and the HDF5-based v7.3) through libmatio; it has no CMake package.
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
# rotavg::core dlopens it by its soname (core/src/io/arrays/matio_library.hpp).
find_library(ROTAVG_MATIO_LIBRARY NAMES matio HINTS ${MATIO_LIBRARY_DIRS} REQUIRED)
execute_process(COMMAND objdump -p ${ROTAVG_MATIO_LIBRARY} OUTPUT_VARIABLE ROTAVG_MATIO_DUMP)
string(REGEX MATCH "SONAME +([^\n]+)" ROTAVG_MATIO_SONAME_LINE "${ROTAVG_MATIO_DUMP}")
set(ROTAVG_MATIO_SONAME "${CMAKE_MATCH_1}")
if(NOT ROTAVG_MATIO_SONAME)
  message(FATAL_ERROR "cannot read the soname of ${ROTAVG_MATIO_LIBRARY} (objdump -p)")
endif()
find_package(ZLIB REQUIRED)  # deflated .npz entries
include(GNUInstallDirs)
# The Python module (python/): Debian's interpreter, which has NumPy (a python3
# earlier on PATH may not), and pybind11. On by default where both are found;
# off under the sanitizers: an ASan-built module does not load into a plain
# interpreter.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
set(ROTAVG_PYTHON_FOUND OFF)
if(NOT ROTAVG_SANITIZE)
  find_package(Python3 COMPONENTS Interpreter Development.Module NumPy QUIET)
  if(Python3_FOUND)
    find_package(pybind11 CONFIG QUIET)
    set(ROTAVG_PYTHON_FOUND ${pybind11_FOUND})
  endif()
endif()
option(ROTAVG_PYTHON "Build the rotavg Python module (pybind11, NumPy)" ${ROTAVG_PYTHON_FOUND})
if(ROTAVG_PYTHON AND NOT ROTAVG_PYTHON_FOUND)
  message(FATAL_ERROR "ROTAVG_PYTHON needs Python 3 with NumPy and pybind11 (Debian: python3-dev "
                      "python3-numpy pybind11-dev), and no ROTAVG_SANITIZE")
endif()

add_subdirectory(core)
if(ROTAVG_RENDER)
  add_subdirectory(render)
endif()
if(ROTAVG_RENDER AND ROTAVG_GUI)
  add_subdirectory(widgets)
endif()
add_subdirectory(app)
if(ROTAVG_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(packaging)  # install rules, man pages, completion, .deb
if(ROTAVG_TESTS OR ROTAVG_BENCHMARKS OR ROTAVG_FUZZ)
  enable_testing()
  add_subdirectory(tests)
endif()
