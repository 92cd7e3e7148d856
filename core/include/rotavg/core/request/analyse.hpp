// The one pipeline every front end runs: read -> select -> average ->
// confidence -> dispersion -> outlier flags. `rotavg average`, `render` and
// `plot`, the window's load and subset jobs and the Python module call it
// with a request (analysis_request.hpp) and print, draw or return what it
// gives.
#pragma once

#include <atomic>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "rotavg/core/confidence.hpp"
#include "rotavg/core/io/read_rotations.hpp"
#include "rotavg/core/methods.hpp"
#include "rotavg/core/outliers.hpp"
#include "rotavg/core/request/analysis_request.hpp"
#include "rotavg/core/selection.hpp"

namespace rotavg::request {

struct AnalysisControl {
  // Reading: progress in [0, 1] and the cancel flag (io::ReadControl).
  std::function<void(double)> read_progress;
  // The methods: the fraction of them done, after each.
  std::function<void(double)> method_progress;
  // Once true, reading and every iterative method stop, and analyse throws Cancelled.
  const std::atomic<bool>* cancel = nullptr;
  // Outlier flags of the averaged samples: also when no ri-trim result is asked for
  // and no --outlier-level given (rotavg average --samples wants them).
  bool flag_outliers = false;
};

// What the analysis finds in one set of samples (a whole file, or one group
// of a table: analyse_groups.hpp).
struct SetAnalysis {
  std::optional<SelectionResult> selection;  // when the request selects samples
  std::vector<MethodResult> results;         // in the order of the request's methods
  SetDispersion dispersion;      // of the averaged samples about ri-rv (or the first result)
  bool outliers_wanted = false;  // flags were asked for (or came free with ri-trim)
  std::optional<OutlierFlags> outliers;  // of the averaged samples, when wanted
  std::string no_outliers;               // why there are none, when wanted and failed
};

struct Analysis : SetAnalysis {
  io::ReadResult input;
  std::optional<ConfidenceOptions> confidence;

  // The samples averaged: the selection's, or every sample of the input.
  const RotationSet& set() const { return selection ? selection->subset : input.set; }
  // The outlier flags with the input's row numbers (a selection's flags are
  // by position in the subset): what the JSON and the window name.
  std::optional<OutlierFlags> outliers_by_row() const;
};

// The method ids of the request ("none": none); std::invalid_argument for an
// unknown id.
std::vector<std::string> method_ids(const MethodsRequest& m);

// The regions the request asks for, or none.
std::optional<ConfidenceOptions> confidence_options(const ConfidenceRequest& c);

// Throws io::InputError for bad input, std::invalid_argument for a request
// that does not fit the data (rows past the end, an empty selection, no
// rotations), Cancelled through `control`. Reading's warnings are in
// input.warnings.
Analysis analyse(const AnalysisRequest& request, const AnalysisControl& control = {});
// The same for an input already read (an array in memory, io/read_memory.hpp):
// request.path and request.read are not used.
Analysis analyse(const AnalysisRequest& request, io::ReadResult input,
                 const AnalysisControl& control = {});

// Everything of analyse() after the reading, on `set`: select, average, the
// regions, the dispersion and the outlier flags. The selection's samples are
// `result.selection->subset` when it selects.
// The caveats the reading puts on every result that is not failed (a marker
// cluster let through by --allow-nonrigid); analyse() adds them after analyse_set.
void add_input_caveats(const io::ReadResult& input, std::vector<MethodResult>& results);

SetAnalysis analyse_set(const AnalysisRequest& request, const RotationSet& set,
                        const AnalysisControl& control = {});

}  // namespace rotavg::request
