#include "rotavg/core/request/analysis_json.hpp"

#include "rotavg/core/group_results.hpp"
#include "rotavg/core/results_json.hpp"

namespace rotavg::request {

nlohmann::json analysis_to_json(const AnalysisRequest& request, const Analysis& a) {
  InputSummary summary = input_summary(a.input);
  summary.selected = a.set().size();
  summary.selection = selection_text(request.selection);
  nlohmann::json doc = results_to_json(summary, a.results, &a.dispersion);
  doc["outliers"] = outliers_to_json(a.outliers_by_row());
  if (request.read.drop_missing || request.read.skip_invalid)
    doc["input"]["dropped"] = dropped_to_json(a.input.dropped);
  return doc;
}

}  // namespace rotavg::request
