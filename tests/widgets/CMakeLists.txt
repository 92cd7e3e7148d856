# GUI tests: GoogleTest cases driving the real window with QTest (mouse
# clicks, waits) on an X display. run-with-display.sh uses the current
# DISPLAY or starts a private Xvfb, so plain `ctest` works headless too.
if(NOT TARGET rotavg_widgets)
  return()
endif()
find_package(Qt6 REQUIRED COMPONENTS Test)
# The GUI tests' helpers (gui_test_util.hpp), for tests/bench_gui too.
add_library(rotavg_gui_test_util STATIC gui_test_util.cpp)
target_include_directories(rotavg_gui_test_util PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(rotavg_gui_test_util PUBLIC rotavg::widgets Qt6::Test GTest::gtest
                                                  rotavg_test_support)
target_compile_definitions(rotavg_gui_test_util PRIVATE
    ROTAVG_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/resources/datasets")

# The 277-marker jogging capture (tests/capture's ROTAVG_CAPTURE_DATA) times the survey.
set(shared_capture "${ROTAVG_CAPTURE_DATA}")
if(NOT shared_capture)
  set(shared_capture "${PROJECT_SOURCE_DIR}/../shared/data/capture")
endif()

# Exported SVG figures are parsed (rotavg_svg_check); matio and zlib write the
# test's MAT-file and .npz (rotavg_array_writers); corpus_options.hpp decodes
# tests/fuzz/corpus. Every test (and the discovery run) goes through the display
# wrapper (CROSSCOMPILING_EMULATOR below).
rotavg_add_test(NAME rotavg_widgets_tests OWN_MAIN LABELS gui PREFIX "widgets."
  DISCOVERY_MODE PRE_TEST TIMEOUT 300
  SOURCES test_main.cpp corpus_test.cpp window_test.cpp view_test.cpp dialogs_test.cpp
          desktop_test.cpp
          display_panel_test.cpp format_dialog_test.cpp file_dialog_test.cpp export_test.cpp
          blocking_open.cpp dialog_driver.cpp residual_reference_test.cpp layout_test.cpp
          moving_view_test.cpp points_first_test.cpp confidence_test.cpp
          variable_chooser_test.cpp plot_panel_test.cpp plot_subset_test.cpp loading_state_test.cpp
          subset_test.cpp groups_panel_test.cpp marker_chooser_test.cpp
          sort_test.cpp samples_export_test.cpp session_test.cpp
  LIBS rotavg_gui_test_util rotavg_svg_check rotavg_array_writers
       ${CMAKE_DL_LIBS}  # dlsym: blocking_open.cpp
  INCLUDES ${PROJECT_SOURCE_DIR}/tests/fuzz
  DEFINITIONS ROTAVG_CLI="$<TARGET_FILE:rotavg>"
              ROTAVG_GUI_EXE="$<TARGET_FILE:rotavg-gui>"
              ROTAVG_TEST_DATA_DIR="${PROJECT_SOURCE_DIR}/resources/datasets"
              ROTAVG_TEST_RENDER_PROGRAM="$<TARGET_FILE:rotavg-render>"
              ROTAVG_CORPUS_DIR="${PROJECT_SOURCE_DIR}/tests/fuzz/corpus"
              ROTAVG_GROUPS_TABLE="${PROJECT_SOURCE_DIR}/tests/groups/tables/drill.csv"
              ROTAVG_CAPTURE_DIR="${PROJECT_SOURCE_DIR}/tests/data/capture"
              ROTAVG_SHARED_CAPTURE_DIR="${shared_capture}"
  DEPENDS rotavg rotavg-render  # `rotavg render` execs rotavg-render
  ENVIRONMENT "QT_XCB_GL_INTEGRATION=xcb_glx")
set_target_properties(rotavg_widgets_tests PROPERTIES AUTOMOC ON
    CROSSCOMPILING_EMULATOR ${CMAKE_CURRENT_SOURCE_DIR}/run-with-display.sh)

# The view and picking tests again at device pixel ratios 2 and 1.5 (a
# fractional ratio rounds framebuffer sizes and click positions).
foreach(dpr 2 1.5)
  string(REPLACE "." "_" tag "${dpr}")
  add_test(NAME widgets.Dpr${tag}.ViewAndPicking
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run-with-display.sh
                   $<TARGET_FILE:rotavg_widgets_tests>
                   --gtest_filter=View.*:Window.ClickingAPointSelectsThatSample:WindowSize.ANewWindowFitsTheScreen)
  set_tests_properties(widgets.Dpr${tag}.ViewAndPicking PROPERTIES
      ENVIRONMENT "QT_SCALE_FACTOR=${dpr};ROTAVG_EXPECT_DPR=${dpr};QT_XCB_GL_INTEGRATION=xcb_glx"
      TIMEOUT 300 LABELS gui)
endforeach()

# `rotavg-gui --help` and `--version` answer without a display (headless).
foreach(flag help version)
  add_test(NAME gui_cli.${flag}_without_display
           COMMAND env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM
                   $<TARGET_FILE:rotavg-gui> --${flag})
  set_tests_properties(gui_cli.${flag}_without_display PROPERTIES LABELS headless)
endforeach()
set_tests_properties(gui_cli.help_without_display PROPERTIES
    PASS_REGULAR_EXPRESSION "--export-results <OUT>.*--no-settings")
set_tests_properties(gui_cli.version_without_display PROPERTIES
    PASS_REGULAR_EXPRESSION "^rotavg-gui ${PROJECT_VERSION}")
# Without a display and without --help, it refuses with exit code 2.
add_test(NAME gui_cli.no_display_is_refused
         COMMAND env -u DISPLAY -u WAYLAND_DISPLAY -u QT_QPA_PLATFORM
                 $<TARGET_FILE:rotavg-gui> ${PROJECT_SOURCE_DIR}/resources/datasets/case1.csv)
set_tests_properties(gui_cli.no_display_is_refused PROPERTIES LABELS headless WILL_FAIL TRUE)
