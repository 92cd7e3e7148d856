# Coverage of the confidence regions (issue 11): the program prints the table of
# the README's "How far to trust each average"; a reduced run is a test.
add_executable(coverage coverage.cpp)
target_link_libraries(coverage PRIVATE rotavg::core OpenMP::OpenMP_CXX)
target_include_directories(coverage PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
add_test(NAME coverage_reduced
         COMMAND coverage --trials 300 --bootstrap-trials 50 --replicates 100 --ns 30,100
                 --bootstrap-ns 100 --spreads 1,10 --noises iso,aniso --check 90 99
                 --check-bootstrap 78 100)
set_tests_properties(coverage_reduced PROPERTIES LABELS core)
# Robustness to outliers (issue 11): the program prints the README's "Robust means"
# tables; the run at 50% and 80% outliers asserts the goals of ri-trim.
add_executable(robustness robustness.cpp)
target_link_libraries(robustness PRIVATE rotavg::core OpenMP::OpenMP_CXX)
target_include_directories(robustness PRIVATE ${PROJECT_SOURCE_DIR}/tests/core)
add_test(NAME robustness_goals COMMAND robustness --trials 200 --fractions 50,80 --check ri-trim)
set_tests_properties(robustness_goals PROPERTIES LABELS core)
# Outlier flags (issue 29): the program prints the README's "Outlier flags" tables (clean
# sets flagged at all, planted outliers found, against Best-Fisher); the reduced run asserts
# the goals.
add_executable(outlier_rates outlier_rates.cpp)
target_link_libraries(outlier_rates PRIVATE rotavg::core OpenMP::OpenMP_CXX)
target_include_directories(outlier_rates PRIVATE ${PROJECT_SOURCE_DIR}/tests/core
                                                 ${PROJECT_SOURCE_DIR}/core/src)
add_test(NAME outlier_rates_goals COMMAND outlier_rates --trials 100 --ns 30,100,1000 --check)
set_tests_properties(outlier_rates_goals PROPERTIES LABELS core)
