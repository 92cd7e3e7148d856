# Marker trajectories: the rigid fit, the C3D/TRC/CSV readers (round trips,
# hand-made C3D layouts, bad input) and the pipeline on the simulated capture
# of test case 4.
add_executable(rotavg_marker_tests fit_test.cpp read_c3d_test.cpp c3d_errors_test.cpp
                                   read_marker_text_test.cpp pipeline_test.cpp)
target_link_libraries(rotavg_marker_tests PRIVATE rotavg::core GTest::gtest_main)
gtest_discover_tests(rotavg_marker_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)
