# The installed form, cheaply: the man pages and bash completions against the
# help they were made from, and another CMake project building against
# rotavg::core from a `cmake --install` prefix. tools/check-install.sh does
# the rest (the .deb, the installed programs with the build folder moved).
if(NOT ROTAVG_TESTS)
  return()
endif()
add_test(NAME install.docs COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check-docs.sh
                                   ${PROJECT_BINARY_DIR}/packaging/docs)
set_tests_properties(install.docs PROPERTIES LABELS install)
# A sanitized archive would need the sanitizers' run-time in the consumer too.
if(NOT ROTAVG_SANITIZE)
  add_test(NAME install.consumer
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check-consumer.sh --install ${PROJECT_BINARY_DIR})
  set_tests_properties(install.consumer PROPERTIES LABELS install TIMEOUT 300)
endif()
