# Round trips of every rotation conversion and the Euler-angle sequences.
rotavg_add_test(NAME rotavg_conversions_tests
  SOURCES rotation_conversions_test.cpp euler_test.cpp twist_angle_test.cpp
  LIBS rotavg::core)
