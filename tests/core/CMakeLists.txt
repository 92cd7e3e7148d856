file(GLOB ROTAVG_CORE_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(core_tests ${ROTAVG_CORE_TEST_SOURCES})
target_link_libraries(core_tests PRIVATE rotavg::core GTest::gtest_main OpenMP::OpenMP_CXX)
gtest_discover_tests(core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)
# Internal kernels (methods/fast_math.hpp) are tested directly.
target_include_directories(core_tests PRIVATE ${PROJECT_SOURCE_DIR}/core/src)
