# The hostile corpus (issue 23): bad numbers, formats, options and output paths
# written by hostile_cases.py and run against the built rotavg; every case a right
# answer or a clear refusal with nothing overwritten. Debian's interpreter: the
# script needs only the standard library.
find_program(ROTAVG_SYSTEM_PYTHON python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT ROTAVG_SYSTEM_PYTHON)
  find_program(ROTAVG_SYSTEM_PYTHON python3 REQUIRED)
endif()
add_test(NAME hostile_cases
         COMMAND ${ROTAVG_SYSTEM_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/hostile_cases.py
                 $<TARGET_FILE:rotavg>)
set_tests_properties(hostile_cases PROPERTIES LABELS cli TIMEOUT 600)
