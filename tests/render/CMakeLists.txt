# rotavg::render: image comparison, scene, snapshot (OSMesa), CLI and x11 tests.
if(NOT TARGET rotavg_render)
  return()
endif()

# Every SVG a test writes is parsed with expat (svg_check.hpp).
find_package(EXPAT REQUIRED)

set(ROTAVG_SNAPSHOT_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/snapshot-output)
# The Mesa that renders here: with the one the baselines were made with
# (tests/baselines/MESA_VERSION) the snapshots must match to the pixel.
execute_process(COMMAND dpkg-query -W -f=\${Version} libosmesa6
                OUTPUT_VARIABLE ROTAVG_MESA_VERSION ERROR_QUIET OUTPUT_STRIP_TRAILING_WHITESPACE)
# Sanitizer builds: Mesa's own leaks are suppressed (the rotavg children of
# the CLI tests inherit this).
set(ROTAVG_RENDER_TEST_ENV "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp")

# Headless: OSMesa. rotavg::render_osmesa goes first so its glX* definitions
# and libOSMesa's gl* come before libGL's.
add_executable(rotavg_render_tests
    headless_main.cpp snapshot_cases.cpp snapshot_check.cpp
    image_compare_test.cpp scene_test.cpp snapshot_test.cpp export_test.cpp
    box_axes_test.cpp vector_fixups_test.cpp figure_keys_test.cpp scene_parts_test.cpp svg_check.cpp
    vtk_errors_test.cpp display_options_test.cpp figure_clarity_test.cpp
    plot_test.cpp plot_cases.cpp live_plot_test.cpp outlier_crosses_test.cpp legend_rows_test.cpp)
target_link_libraries(rotavg_render_tests PRIVATE rotavg::render_osmesa rotavg::render GTest::gtest
    EXPAT::EXPAT)
# The render library's internals under test (box axes, keys, scene parts, vector repairs).
target_include_directories(rotavg_render_tests PRIVATE ${PROJECT_SOURCE_DIR}/render/src)
target_compile_definitions(rotavg_render_tests PRIVATE
    ROTAVG_BASELINE_DIR="${PROJECT_SOURCE_DIR}/tests/baselines"
    ROTAVG_SNAPSHOT_OUTPUT_DIR="${ROTAVG_SNAPSHOT_OUTPUT_DIR}"
    ROTAVG_MESA_VERSION="${ROTAVG_MESA_VERSION}")
gtest_discover_tests(rotavg_render_tests DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "render" ENVIRONMENT "${ROTAVG_RENDER_TEST_ENV}")

# `rotavg render` end to end: exit codes, messages, no partial files, --help;
# render --reference and compare (with tests/cli's runner).
if(TARGET rotavg)
  add_executable(rotavg_render_cli_tests render_cli_test.cpp render_help_test.cpp
      render_reproducible_test.cpp svg_check.cpp reference_cli_test.cpp plot_cli_test.cpp
      ${PROJECT_SOURCE_DIR}/tests/cli/run_rotavg.cpp)
  target_link_libraries(rotavg_render_cli_tests PRIVATE rotavg::render GTest::gtest GTest::gtest_main
      EXPAT::EXPAT)
  target_compile_definitions(rotavg_render_cli_tests PRIVATE
      ROTAVG_EXE="$<TARGET_FILE:rotavg>"
      ROTAVG_DATASETS="${PROJECT_SOURCE_DIR}/resources/datasets"
      ROTAVG_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/cli-tmp"
      ROTAVG_PENDULUM="${PROJECT_SOURCE_DIR}/resources/datasets/pendulum.csv")
  add_dependencies(rotavg_render_cli_tests rotavg rotavg-render)  # `rotavg render` execs rotavg-render
  gtest_discover_tests(rotavg_render_cli_tests DISCOVERY_TIMEOUT 60
      PROPERTIES LABELS "render" ENVIRONMENT "${ROTAVG_RENDER_TEST_ENV}")

  # The README's CI example job against this build: its references
  # (examples/ci/) must stay those of the figure and numbers rotavg makes.
  add_test(NAME ci_example COMMAND ${PROJECT_SOURCE_DIR}/tools/ci-example.sh
      $<TARGET_FILE:rotavg> ${CMAKE_CURRENT_BINARY_DIR}/ci-example)
  set_tests_properties(ci_example PROPERTIES LABELS "render"
      ENVIRONMENT "${ROTAVG_RENDER_TEST_ENV}")
endif()

# The x11 backend, cross-checked against the OSMesa baselines. Registered at
# ctest time only when DISPLAY is set (run: xvfb-run -a ctest -L x11
# --no-tests=error), so a headless run neither skips nor passes it.
add_executable(rotavg_render_x11_tests
    x11_main.cpp snapshot_cases.cpp snapshot_check.cpp x11_test.cpp)
target_link_libraries(rotavg_render_x11_tests PRIVATE rotavg::render_osmesa rotavg::render GTest::gtest)
target_compile_definitions(rotavg_render_x11_tests PRIVATE
    ROTAVG_BASELINE_DIR="${PROJECT_SOURCE_DIR}/tests/baselines"
    ROTAVG_SNAPSHOT_OUTPUT_DIR="${ROTAVG_SNAPSHOT_OUTPUT_DIR}-x11"
    $<$<TARGET_EXISTS:rotavg>:ROTAVG_EXE="$<TARGET_FILE:rotavg>">)
if(TARGET rotavg)
  add_dependencies(rotavg_render_x11_tests rotavg rotavg-render)
endif()
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/x11_tests.cmake CONTENT
"if(DEFINED ENV{DISPLAY} AND NOT \"\$ENV{DISPLAY}\" STREQUAL \"\")
  add_test(render_x11 \"$<TARGET_FILE:rotavg_render_x11_tests>\")
  set_tests_properties(render_x11 PROPERTIES LABELS x11 TIMEOUT 300
                       ENVIRONMENT \"${ROTAVG_RENDER_TEST_ENV}\")
endif()
")
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/x11_tests.cmake)
