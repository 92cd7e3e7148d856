# What every test shares (issue 24): the one temporary directory (TempDir), the
# one file slurp (read_file) and the one child-process runner (run_program,
# run_shell, Child). Linked into every test by rotavg_add_test.
add_library(rotavg_test_support STATIC temp_dir.cpp read_file.cpp run_program.cpp)
target_include_directories(rotavg_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
