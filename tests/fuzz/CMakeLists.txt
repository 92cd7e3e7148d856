# libFuzzer target on the data set parser (text, .npy and .npz in memory, and,
# detected by their bytes, C3D/TRC/marker-CSV files fitted into rotations); only with -DROTAVG_FUZZ=ON and clang:
#   cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang \
#         -DROTAVG_FUZZ=ON -DROTAVG_RENDER=OFF -DROTAVG_GUI=OFF
#   cmake --build build-fuzz --target fuzz_parse_rotations -j2
#   tests/fuzz/run-fuzz.sh build-fuzz 60
if(ROTAVG_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "ROTAVG_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  # The reader's own sources, instrumented; the rest comes from rotavg::core.
  set(ROTAVG_READER_SOURCES
    ${PROJECT_SOURCE_DIR}/core/src/io/arrays/array_blocks.cpp
    ${PROJECT_SOURCE_DIR}/core/src/io/arrays/array_choice.cpp
    ${PROJECT_SOURCE_DIR}/core/src/io/arrays/array_file.cpp
    ${PROJECT_SOURCE_DIR}/core/src/io/arrays/array_rotations.cpp
    ${PROJECT_SOURCE_DIR}/core/src/io/arrays/array_shape.cpp
    ${PROJECT_SOURCE_DIR}/core/src/io/arrays/npy_header.cpp
    ${PROJECT_SOURCE_DIR}/core/src/io/arrays/read_npy.cpp
    ${PROJECT_SOURCE_DIR}/core/src/io/arrays/zip_directory.cpp
    ${PROJECT_SOURCE_DIR}/core/src/io/input_error.cpp
    ${PROJECT_SOURCE_DIR}/core/src/io/text/first_line.cpp
    ${PROJECT_SOURCE_DIR}/core/src/io/text/read_convert.cpp
    ${PROJECT_SOURCE_DIR}/core/src/io/text/read_diagnostics.cpp
    ${PROJECT_SOURCE_DIR}/core/src/io/rotation_format.cpp
    ${PROJECT_SOURCE_DIR}/core/src/io/read_input.cpp
    ${PROJECT_SOURCE_DIR}/core/src/io/text/read_layout.cpp
    ${PROJECT_SOURCE_DIR}/core/src/io/read_rotations.cpp
    ${PROJECT_SOURCE_DIR}/core/src/io/sniff.cpp
    ${PROJECT_SOURCE_DIR}/core/src/io/text/read_rows.cpp
    ${PROJECT_SOURCE_DIR}/core/src/io/text/read_stream.cpp
    ${PROJECT_SOURCE_DIR}/core/src/io/text/read_table.cpp
    ${PROJECT_SOURCE_DIR}/core/src/io/text/read_text.cpp
    # Marker files (C3D, TRC, marker CSV), which parse_rotations detects and fits.
    ${PROJECT_SOURCE_DIR}/core/src/io/markers/c3d_parameters.cpp
    ${PROJECT_SOURCE_DIR}/core/src/io/markers/marker_columns.cpp
    ${PROJECT_SOURCE_DIR}/core/src/io/markers/marker_text.cpp
    ${PROJECT_SOURCE_DIR}/core/src/io/markers/markers_c3d.cpp
    ${PROJECT_SOURCE_DIR}/core/src/io/markers/markers_csv.cpp
    ${PROJECT_SOURCE_DIR}/core/src/io/markers/markers_trc.cpp
    ${PROJECT_SOURCE_DIR}/core/src/io/markers/read_marker_set.cpp
    ${PROJECT_SOURCE_DIR}/core/src/io/markers/read_markers.cpp
    ${PROJECT_SOURCE_DIR}/core/src/markers/fit_frame.cpp
    ${PROJECT_SOURCE_DIR}/core/src/markers/fit_markers.cpp
    ${PROJECT_SOURCE_DIR}/core/src/markers/select_markers.cpp)
  add_executable(fuzz_parse_rotations fuzz_parse_rotations.cpp ${ROTAVG_READER_SOURCES})
  target_compile_options(fuzz_parse_rotations PRIVATE -fsanitize=fuzzer,address,undefined
                                                      -fno-sanitize-recover=undefined -g)
  target_link_options(fuzz_parse_rotations PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(fuzz_parse_rotations PRIVATE rotavg::core FastFloat::fast_float ZLIB::ZLIB)
  # The reader's sources include their private headers by paths under core/src.
  target_include_directories(fuzz_parse_rotations PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
endif()
