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

# Test code other folders use too: the SVG check (tests/widgets) and the plot
# cases (tests/bench_plot). Their headers are in this folder.
add_library(rotavg_svg_check STATIC svg_check.cpp)
target_include_directories(rotavg_svg_check PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rotavg_svg_check PUBLIC GTest::gtest PRIVATE EXPAT::EXPAT
                                              rotavg_test_support)
add_library(rotavg_plot_cases STATIC plot_cases.cpp)
target_include_directories(rotavg_plot_cases PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rotavg_plot_cases PUBLIC rotavg::render)

# Headless: OSMesa. rotavg::render_osmesa goes first so its glX* definitions
# and libOSMesa's gl* come before libGL's.
# The render library's internals under test (box axes, keys, scene parts, vector repairs).
rotavg_add_test(NAME rotavg_render_tests OWN_MAIN LABELS render
  SOURCES headless_main.cpp snapshot_cases.cpp snapshot_check.cpp image_compare_test.cpp
          scene_test.cpp snapshot_test.cpp export_test.cpp box_axes_test.cpp
          vector_fixups_test.cpp figure_keys_test.cpp scene_parts_test.cpp vtk_errors_test.cpp
          display_options_test.cpp figure_clarity_test.cpp plot_test.cpp live_plot_test.cpp
          outlier_crosses_test.cpp legend_rows_test.cpp figure_request_test.cpp
          plot_ranges_test.cpp palette_test.cpp
  LIBS rotavg::render_osmesa rotavg::render rotavg_svg_check rotavg_plot_cases
  INCLUDES ${PROJECT_SOURCE_DIR}/render/src
  DEFINITIONS ROTAVG_BASELINE_DIR="${PROJECT_SOURCE_DIR}/tests/baselines"
              ROTAVG_SNAPSHOT_OUTPUT_DIR="${ROTAVG_SNAPSHOT_OUTPUT_DIR}"
              ROTAVG_MESA_VERSION="${ROTAVG_MESA_VERSION}"
  ENVIRONMENT "${ROTAVG_RENDER_TEST_ENV}")

# `rotavg render` end to end: exit codes, messages, no partial files, --help;
# render --reference and compare (with tests/cli's runner).
if(TARGET rotavg)
  rotavg_add_test(NAME rotavg_render_cli_tests LABELS render
    SOURCES render_cli_test.cpp render_help_test.cpp render_reproducible_test.cpp
            reference_cli_test.cpp plot_cli_test.cpp
    LIBS rotavg::render rotavg_svg_check rotavg_cli_test_util
    DEFINITIONS ROTAVG_EXE="$<TARGET_FILE:rotavg>"
                ROTAVG_DATASETS="${PROJECT_SOURCE_DIR}/resources/datasets"
                ROTAVG_TEST_TMP="${CMAKE_CURRENT_BINARY_DIR}/cli-tmp"
                ROTAVG_PENDULUM="${PROJECT_SOURCE_DIR}/resources/datasets/pendulum.csv"
    DEPENDS rotavg rotavg-render  # `rotavg render` execs rotavg-render
    ENVIRONMENT "${ROTAVG_RENDER_TEST_ENV}")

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
rotavg_add_test(NAME rotavg_render_x11_tests OWN_MAIN NO_DISCOVER
  SOURCES x11_main.cpp snapshot_cases.cpp snapshot_check.cpp x11_test.cpp
  LIBS rotavg::render_osmesa rotavg::render
  DEFINITIONS ROTAVG_BASELINE_DIR="${PROJECT_SOURCE_DIR}/tests/baselines"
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
