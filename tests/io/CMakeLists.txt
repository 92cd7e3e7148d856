# The data set reader: formats, detection, error positions, robustness, large
# inputs, standard input, NumPy and MAT-files, and the command line's input options.
if(ROTAVG_TESTS)
  add_executable(rotavg_io_tests
    read_formats_test.cpp
    read_detect_test.cpp
    read_errors_test.cpp
    read_options_test.cpp
    read_robustness_test.cpp
    read_large_test.cpp
    read_stdin_test.cpp
    read_header_test.cpp
    read_refusals_test.cpp
    read_binary_test.cpp
    read_stream_test.cpp
    read_control_test.cpp
    input_options_test.cpp
    read_npy_test.cpp
    read_npy_errors_test.cpp
    read_numpy_files_test.cpp
    read_mat_test.cpp
    read_times_test.cpp
    list_arrays_test.cpp
    mat_corruption_test.cpp
    input_bounds_test.cpp
    ${PROJECT_SOURCE_DIR}/app/cli/input_options.cpp)
  target_include_directories(rotavg_io_tests PRIVATE ${PROJECT_SOURCE_DIR}/app)
  # matio writes the MAT-files of read_mat_test, zlib the deflated .npz of npy_writer.hpp,
  # libhdf5 (in matio's link line) the h5py-like v7.3 files of input_bounds_test.
  target_link_libraries(rotavg_io_tests PRIVATE rotavg::core CLI11::CLI11 GTest::gtest_main
                                                PkgConfig::MATIO ZLIB::ZLIB)
  target_compile_definitions(rotavg_io_tests PRIVATE
                             ROTAVG_NUMPY_FILES="${CMAKE_CURRENT_SOURCE_DIR}/numpy_files")
  # Under ASan a malloc the system would refuse aborts instead: libmatio asks for
  # what a corrupted MAT-file header says (154 GB in MatCorruption) and must see
  # NULL, as without the sanitizer. C++ `new` still aborts on such a size.
  gtest_discover_tests(rotavg_io_tests PROPERTIES ENVIRONMENT
                       "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1:allocator_may_return_null=1")
endif()
