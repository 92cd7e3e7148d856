# Choosing the samples to average (selection.hpp): rows, time ranges, the sign
# of the angle about an axis or a method's axis, the inverse, the exclusion
# mask, the command-line forms and their messages, and the speed of one pass;
# the request's option tables, written down and read back.
rotavg_add_test(NAME selection_tests LABELS core
  SOURCES selection_test.cpp parse_selection_test.cpp request_arguments_test.cpp
  LIBS rotavg::core)
