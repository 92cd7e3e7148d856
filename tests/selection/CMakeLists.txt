# Choosing the samples to average (selection.hpp): rows, time ranges, the sign
# of the angle about an axis or a method's axis, the inverse, the exclusion
# mask, the command-line forms and their messages, and the speed of one pass.
add_executable(selection_tests selection_test.cpp parse_selection_test.cpp request_arguments_test.cpp)
target_link_libraries(selection_tests PRIVATE rotavg::core GTest::gtest_main)
gtest_discover_tests(selection_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)
