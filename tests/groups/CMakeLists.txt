# Tables of many sets (issue 26): the reader's --columns, --drop-missing,
# --skip-invalid, --group-by and --group; request::analyse_groups on the two
# real tables in tables/ (drill.csv, nickel.csv.gz: see tables/README.md),
# each group against its rows averaged alone; the grouped JSON, CSV and record.
rotavg_add_test(NAME groups_tests LABELS core
  SOURCES read_groups_test.cpp analyse_groups_test.cpp
  LIBS rotavg::core OpenMP::OpenMP_CXX ZLIB::ZLIB
  DEFINITIONS ROTAVG_TABLES="${CMAKE_CURRENT_SOURCE_DIR}/tables")
