# Internal kernels (methods/fast_math.hpp) are tested directly: core/src is on the path.
rotavg_add_test(NAME core_tests LABELS core
  SOURCES damped_newton_test.cpp fast_math_test.cpp gradient_test.cpp honest_results_test.cpp
          hostile_numbers_test.cpp method_properties_test.cpp paper_tables_test.cpp
          kernel_choice_test.cpp property_suite_test.cpp robust_test.cpp newton_kernels_test.cpp
          rotvec_sum_test.cpp confidence_test.cpp global_check_test.cpp hinge_axis_test.cpp
          pendulum_axis_test.cpp
  LIBS rotavg::core OpenMP::OpenMP_CXX
  INCLUDES ${PROJECT_SOURCE_DIR}/core/src)
