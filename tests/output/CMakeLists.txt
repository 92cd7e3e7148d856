# io::OutputFile, the one output-file writer (files, links, FIFOs, devices),
# the text checks of figure titles, the results CSV of Export Results, and
# the check of results against a stored --json document (average --expect).
add_executable(rotavg_output_tests output_file_test.cpp text_test.cpp results_csv_test.cpp
                                   results_expect_test.cpp)
target_link_libraries(rotavg_output_tests PRIVATE rotavg::core GTest::gtest_main)
gtest_discover_tests(rotavg_output_tests PROPERTIES LABELS core)
