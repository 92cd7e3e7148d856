# Marker trajectories: the rigid fit, the C3D/TRC/CSV readers (round trips,
# hand-made C3D layouts, bad input) and the pipeline on the simulated capture
# of test case 4.
rotavg_add_test(NAME rotavg_marker_tests LABELS core
  SOURCES fit_test.cpp read_c3d_test.cpp c3d_errors_test.cpp read_marker_text_test.cpp
          pipeline_test.cpp survey_test.cpp rigidity_test.cpp relative_test.cpp
  LIBS rotavg::core)
