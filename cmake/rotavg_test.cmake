# rotavg_add_test(): one GoogleTest executable and its ctest cases (issue 24),
# after F3D's f3d_test(): a new test file is one more name in SOURCES.
#
#   rotavg_add_test(NAME target SOURCES a_test.cpp ...
#                   [LIBS lib ...]          linked PRIVATE (rotavg_test_support always)
#                   [LABELS label ...]      ctest labels of every discovered case
#                   [DEFINITIONS D=v ...]   compile definitions
#                   [ENVIRONMENT N=v ...]   environment of every discovered case
#                   [INCLUDES dir ...]      private include directories
#                   [DEPENDS target ...]    built first (the programs a test runs)
#                   [PREFIX prefix]         TEST_PREFIX of the discovered names
#                   [TIMEOUT seconds]       ctest TIMEOUT of every case
#                   [DISCOVERY_MODE POST_BUILD|PRE_TEST]
#                   [OWN_MAIN]              the sources have main(): link GTest::gtest only
#                   [NO_DISCOVER])          build it, register no case (the caller does)
include_guard(GLOBAL)
include(GoogleTest)

function(rotavg_add_test)
  cmake_parse_arguments(PARSE_ARGV 0 T "OWN_MAIN;NO_DISCOVER" "NAME;PREFIX;TIMEOUT;DISCOVERY_MODE"
                        "SOURCES;LIBS;LABELS;DEFINITIONS;ENVIRONMENT;INCLUDES;DEPENDS")
  if(NOT T_NAME OR NOT T_SOURCES)
    message(FATAL_ERROR "rotavg_add_test: NAME and SOURCES are required")
  endif()
  if(T_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "rotavg_add_test(${T_NAME}): unknown arguments ${T_UNPARSED_ARGUMENTS}")
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  if(T_OWN_MAIN)
    set(gtest GTest::gtest)
  else()
    set(gtest GTest::gtest_main)
  endif()
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} rotavg_test_support ${gtest})
  if(T_DEFINITIONS)
    target_compile_definitions(${T_NAME} PRIVATE ${T_DEFINITIONS})
  endif()
  if(T_INCLUDES)
    target_include_directories(${T_NAME} PRIVATE ${T_INCLUDES})
  endif()
  if(T_DEPENDS)
    add_dependencies(${T_NAME} ${T_DEPENDS})
  endif()
  if(T_NO_DISCOVER)
    return()
  endif()
  set(discover DISCOVERY_TIMEOUT 60)
  if(T_PREFIX)
    list(APPEND discover TEST_PREFIX "${T_PREFIX}")
  endif()
  if(T_DISCOVERY_MODE)
    list(APPEND discover DISCOVERY_MODE ${T_DISCOVERY_MODE})
  endif()
  set(properties)
  if(T_LABELS)
    list(JOIN T_LABELS "\\;" labels)
    list(APPEND properties LABELS "${labels}")
  endif()
  if(T_ENVIRONMENT)
    list(JOIN T_ENVIRONMENT "\\;" environment)
    list(APPEND properties ENVIRONMENT "${environment}")
  endif()
  if(T_TIMEOUT)
    list(APPEND properties TIMEOUT ${T_TIMEOUT})
  endif()
  if(properties)
    list(APPEND discover PROPERTIES ${properties})
  endif()
  gtest_discover_tests(${T_NAME} ${discover})
endfunction()
