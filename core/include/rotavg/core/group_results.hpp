// The results of a table of many sets (analyse_groups.hpp) as `rotavg average
// --group-by --json` writes them, as a CSV of one row per group and method
// (key columns first: ready for pandas or R), and as a record for --expect.
// Each comes whole or a group at a time (for the streamed analyse_groups).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "rotavg/core/io/row_groups.hpp"
#include "rotavg/core/request/analyse_groups.hpp"
#include "rotavg/core/results_expect.hpp"

namespace rotavg {

// {"missing": m, "invalid": k}
nlohmann::json dropped_to_json(const io::DroppedRows& dropped);

// The document: {"input": {"path", "format", "rows" (read, dropped ones
// included), "groups", "key_columns", "dropped"}, "groups": [{"key": {"COL":
// "text", ...}, "input": {as results_to_json's, with "dropped"}, "methods":
// [...], "dispersion", "outliers"}]}; `selection` is the selection as given
// (request::selection_text).
nlohmann::json grouped_results_to_json(const request::GroupedAnalysis& a,
                                       const std::string& selection);
// Its "input", and one element of its "groups".
nlohmann::json grouped_input_to_json(const io::ReadResult& input);
nlohmann::json group_to_json(const io::ReadResult& input, const request::GroupResult& g,
                             const std::string& selection);

// Header: the key columns, then "count" (the samples averaged), then
// results_csv_text's columns; one row per group and method.
std::string grouped_results_csv(const request::GroupedAnalysis& a);
std::string grouped_csv_header(const io::ReadResult& input);
std::string group_csv_rows(const request::GroupResult& g);

// The comparable part: the rows read, and each group's record (its key as "COL=text, ...").
ResultsRecord record_of(const request::GroupedAnalysis& a, const std::string& selection);
GroupRecord group_record(const io::ReadResult& input, const request::GroupResult& g,
                         const std::string& selection);

}  // namespace rotavg
