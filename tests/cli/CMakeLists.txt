# End-to-end tests of the built `rotavg` binary: help, averaging the bundled data sets,
# JSON shape and numbers, checks against an expected JSON (--expect), bad input,
# generate round trips, NumPy and MAT-files, a large file, and how `rotavg render` and `rotavg compare`
# reach rotavg-render.
find_package(nlohmann_json 3 REQUIRED)
rotavg_add_test(NAME rotavg_cli_tests LABELS cli
  SOURCES help_test.cpp average_test.cpp json_test.cpp bad_input_test.cpp
          generate_roundtrip_test.cpp large_input_test.cpp output_failure_test.cpp
          render_launch_test.cpp reproducible_output_test.cpp expect_test.cpp confidence_test.cpp
          array_input_test.cpp array_pipe_test.cpp markers_test.cpp selection_test.cpp
          samples_test.cpp hinge_axis_test.cpp exclude_test.cpp no_data_lost_test.cpp
          generate_bounds_test.cpp auxiliary_input_test.cpp
  # angles.hpp only (header constants); the tests exercise the binary, not the library.
  # tests/io's NumPy writer and matio write the array files of array_input_test.
  LIBS rotavg_cli_test_util rotavg_array_writers Eigen3::Eigen nlohmann_json::nlohmann_json
       PkgConfig::MATIO ZLIB::ZLIB
  INCLUDES ${PROJECT_SOURCE_DIR}/core/include
  DEFINITIONS ROTAVG_EXE="$<TARGET_FILE:rotavg>"
              ROTAVG_DATASETS="${PROJECT_SOURCE_DIR}/resources/datasets"
              ROTAVG_EXPECTED_VERSION="${PROJECT_VERSION}"
              ROTAVG_STATIC=$<BOOL:$<TARGET_PROPERTY:rotavg,ROTAVG_STATIC>>
  DEPENDS rotavg)
if(TARGET rotavg-render)
  target_compile_definitions(rotavg_cli_tests PRIVATE ROTAVG_HAVE_RENDER=1)
  add_dependencies(rotavg_cli_tests rotavg-render)
endif()
# run_rotavg.hpp: `rotavg` in a child process, for the tests of other folders too
# (tests/render). The including target defines ROTAVG_EXE and ROTAVG_DATASETS.
add_library(rotavg_cli_test_util INTERFACE)
target_include_directories(rotavg_cli_test_util INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rotavg_cli_test_util INTERFACE rotavg_test_support)
