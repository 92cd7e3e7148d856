# The paper's test-case generators, the rigid fit behind the pendulum, the CSV writer,
# and `rotavg generate` end to end (the built binary, passed in by path).
rotavg_add_test(NAME rotavg_generators_tests
  SOURCES generators_test.cpp pendulum_test.cpp write_rotations_test.cpp cli_generate_test.cpp
          datasets_test.cpp generator_bounds_test.cpp
  LIBS rotavg::core
  DEFINITIONS ROTAVG_EXE="$<TARGET_FILE:rotavg>"
              ROTAVG_DATASETS="${PROJECT_SOURCE_DIR}/resources/datasets"
  DEPENDS rotavg)
