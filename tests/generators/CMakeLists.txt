# The paper's test-case generators, the rigid fit behind the pendulum, the CSV writer,
# and `rotavg generate` end to end (the built binary, passed in by path).
add_executable(rotavg_generators_tests generators_test.cpp pendulum_test.cpp
                                       write_rotations_test.cpp cli_generate_test.cpp
                                       datasets_test.cpp generator_bounds_test.cpp)
target_link_libraries(rotavg_generators_tests PRIVATE rotavg::core GTest::gtest_main)
target_compile_definitions(rotavg_generators_tests PRIVATE ROTAVG_EXE="$<TARGET_FILE:rotavg>"
                           ROTAVG_DATASETS="${PROJECT_SOURCE_DIR}/resources/datasets")
add_dependencies(rotavg_generators_tests rotavg)
gtest_discover_tests(rotavg_generators_tests)
