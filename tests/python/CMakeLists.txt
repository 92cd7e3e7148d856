# The Python module's tests (pytest, Debian's python3-pytest), one ctest case
# per file, run by Debian's interpreter with the build tree's package first on
# PYTHONPATH (as the README's "From Python" says to use it from the build).
if(NOT ROTAVG_PYTHON OR NOT ROTAVG_TESTS)
  return()
endif()
set(ROTAVG_PYTHON_TESTS test_cli_equality test_scipy test_bad_input test_leaks test_readme
    test_interrupt test_options test_markers test_groups)
foreach(name ${ROTAVG_PYTHON_TESTS})
  add_test(NAME python_${name}
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/${name}.py)
  set_tests_properties(python_${name} PROPERTIES LABELS python
    ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;ROTAVG_EXE=$<TARGET_FILE:rotavg>;ROTAVG_SOURCE_DIR=${PROJECT_SOURCE_DIR};ROTAVG_PYTHON=${Python3_EXECUTABLE}")
endforeach()
