# Round trips of every rotation conversion and the Euler-angle sequences.
add_executable(rotavg_conversions_tests rotation_conversions_test.cpp euler_test.cpp
                                        twist_angle_test.cpp)
target_link_libraries(rotavg_conversions_tests PRIVATE rotavg::core GTest::gtest_main)
gtest_discover_tests(rotavg_conversions_tests)
