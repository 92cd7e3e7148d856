# The data set reader: formats, detection, error positions, robustness, large
# inputs, standard input, NumPy and MAT-files, and the command line's input options.

# npy_writer.hpp and mat_writer.hpp: the NumPy and MAT-files the tests of other
# folders write too (tests/cli, tests/widgets). matio writes the MAT-files, zlib
# the deflated .npz.
add_library(rotavg_array_writers INTERFACE)
target_include_directories(rotavg_array_writers INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rotavg_array_writers INTERFACE PkgConfig::MATIO ZLIB::ZLIB)

if(ROTAVG_TESTS)
  # Under ASan a malloc the system would refuse aborts instead: libmatio asks for
  # what a corrupted MAT-file header says (154 GB in MatCorruption) and must see
  # NULL, as without the sanitizer. C++ `new` still aborts on such a size.
  # rotavg_cli (app/CMakeLists.txt): the command line's input options under test.
  # libhdf5 (in matio's link line) writes the h5py-like v7.3 files of input_bounds_test.
  rotavg_add_test(NAME rotavg_io_tests
    SOURCES read_formats_test.cpp read_detect_test.cpp read_errors_test.cpp read_options_test.cpp
            read_robustness_test.cpp read_large_test.cpp read_stdin_test.cpp read_header_test.cpp
            read_refusals_test.cpp read_binary_test.cpp read_stream_test.cpp
            read_control_test.cpp input_options_test.cpp read_npy_test.cpp
            read_npy_errors_test.cpp read_numpy_files_test.cpp read_mat_test.cpp
            read_times_test.cpp list_arrays_test.cpp mat_corruption_test.cpp
            input_bounds_test.cpp
    LIBS rotavg_cli rotavg::core rotavg_array_writers
    DEFINITIONS ROTAVG_NUMPY_FILES="${CMAKE_CURRENT_SOURCE_DIR}/numpy_files"
    ENVIRONMENT "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:allocator_may_return_null=1")
endif()
