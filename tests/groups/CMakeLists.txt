# Tables of many sets (issue 26): the reader's --columns, --drop-missing,
# --skip-invalid, --group-by and --group; request::analyse_groups on the two
# real tables in tables/ (drill.csv, nickel.csv.gz: see tables/README.md),
# each group against its rows averaged alone; the grouped JSON, CSV and record.
rotavg_add_test(NAME groups_tests LABELS core
  SOURCES read_groups_test.cpp analyse_groups_test.cpp
  LIBS rotavg::core OpenMP::OpenMP_CXX ZLIB::ZLIB
  DEFINITIONS ROTAVG_TABLES="${CMAKE_CURRENT_SOURCE_DIR}/tables")

# The command line: rotavg average --group-by on drill.csv, rotavg render --group-by.
rotavg_add_test(NAME groups_cli_tests LABELS cli
  SOURCES groups_cli_test.cpp
  LIBS nlohmann_json::nlohmann_json
  DEFINITIONS ROTAVG_EXE="$<TARGET_FILE:rotavg>"
              ROTAVG_TABLES="${CMAKE_CURRENT_SOURCE_DIR}/tables"
  DEPENDS rotavg)
if(TARGET rotavg-render)
  target_compile_definitions(groups_cli_tests PRIVATE ROTAVG_HAVE_RENDER=1)
  add_dependencies(groups_cli_tests rotavg-render)
endif()
