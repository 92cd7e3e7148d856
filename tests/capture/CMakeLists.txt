# Real captures from six systems (issue 25): every file of the shared capture
# folder read, listed and its proposed clusters fitted. The folder is the
# cache variable ROTAVG_CAPTURE_DATA; tests/data/capture holds copies of the
# licence-stated ones (BSD-3, MIT, Apache-2.0) that always run.
set(ROTAVG_CAPTURE_DATA "${PROJECT_SOURCE_DIR}/../shared/data/capture" CACHE PATH
    "Folder of real C3D/TRC captures for the tests (../shared/data/capture)")
get_filename_component(capture_dir "${ROTAVG_CAPTURE_DATA}" ABSOLUTE)
if(NOT EXISTS "${capture_dir}/README.md")
  message(STATUS "Capture folder ${capture_dir} absent: the capture tests read only "
                 "tests/data/capture (set ROTAVG_CAPTURE_DATA for all 21 files)")
  set(capture_dir "")
endif()
rotavg_add_test(NAME rotavg_capture_tests LABELS core
  SOURCES read_capture_test.cpp
  LIBS rotavg::core
  DEFINITIONS ROTAVG_CAPTURE_DIR="${capture_dir}"
              ROTAVG_CAPTURE_COPIES="${PROJECT_SOURCE_DIR}/tests/data/capture")
find_package(nlohmann_json 3 REQUIRED)
rotavg_add_test(NAME rotavg_capture_cli_tests LABELS cli
  SOURCES list_capture_test.cpp rigidity_capture_test.cpp
  LIBS rotavg_cli_test_util nlohmann_json::nlohmann_json
  DEFINITIONS ROTAVG_EXE="$<TARGET_FILE:rotavg>"
              ROTAVG_DATASETS="${PROJECT_SOURCE_DIR}/resources/datasets"
              ROTAVG_CAPTURE_DIR="${capture_dir}"
              ROTAVG_CAPTURE_COPIES="${PROJECT_SOURCE_DIR}/tests/data/capture"
  DEPENDS rotavg)
