# io::OutputFile, the one output-file writer (files, links, FIFOs, devices),
# the text checks of figure titles, the results CSV of Export Results, and
# the check of results against a stored --json document (average --expect).
rotavg_add_test(NAME rotavg_output_tests LABELS core
  SOURCES output_file_test.cpp text_test.cpp results_csv_test.cpp results_expect_test.cpp
  LIBS rotavg::core)
