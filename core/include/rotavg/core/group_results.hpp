// The results of a table of many sets (analyse_groups.hpp) as `rotavg average
// --group-by --json` writes them, as a CSV of one row per group and method
// (key columns first: ready for pandas or R), and as a record for --expect.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "rotavg/core/io/row_groups.hpp"
#include "rotavg/core/request/analyse_groups.hpp"
#include "rotavg/core/results_expect.hpp"

namespace rotavg {

// {"missing": m, "invalid": k}
nlohmann::json dropped_to_json(const io::DroppedRows& dropped);

// {"input": {"path", "format", "rows" (read, dropped ones included), "groups", "key_columns",
// "dropped"}, "groups": [{"key": {"COL": "text", ...}, "input": {as results_to_json's, with
// "dropped"}, "methods": [...], "dispersion", "outliers"}]}; `selection` is the selection as
// given (request::selection_text).
nlohmann::json grouped_results_to_json(const request::GroupedAnalysis& a,
                                       const std::string& selection);

// Header: the key columns, then "count", then results_csv_text's columns.
std::string grouped_results_csv(const request::GroupedAnalysis& a);

// The comparable part: the rows read, and each group's record (its key as "COL=text, ...").
ResultsRecord record_of(const request::GroupedAnalysis& a, const std::string& selection);

}  // namespace rotavg
