// `rotavg average --group-by`: a table of many sets, one result per group
// (request::analyse_groups), as a table, JSON and a CSV of group x method.
#pragma once

#include <functional>
#include <string>

#include "rotavg/core/request/analysis_request.hpp"
#include "rotavg/core/results_expect.hpp"

namespace rotavg::cli {

struct GroupedOutput {
  bool json = false;
  std::string results_csv;                           // --results-csv OUT; empty: none
  std::function<void(const ResultsRecord&)> expect;  // --expect's check, after the output
};

void run_grouped_average(const request::AnalysisRequest& request, const GroupedOutput& output);

}  // namespace rotavg::cli
