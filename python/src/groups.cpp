#include "groups.hpp"

#include <pybind11/stl.h>

#include <map>

#include "analysis_call.hpp"
#include "array_input.hpp"
#include "interruptible.hpp"
#include "request_options.hpp"
#include "rotavg/core/group_results.hpp"
#include "rotavg/core/io/input_error.hpp"
#include "rotavg/core/request/analyse_groups.hpp"

namespace py = pybind11;

namespace rotavg::python {
namespace {

// The groups of the samples by their keys, first appearance first (as the
// text reader's io::RowGroups of a table).
io::RowGroups row_groups(const std::vector<std::string>& columns,
                         const std::vector<std::vector<std::string>>& keys, std::size_t samples) {
  io::RowGroups g;
  g.columns = columns;
  for (std::size_t k = 0; k < keys.size(); ++k)
    if (keys[k].size() != samples)
      throw io::InputError("groups", 0, 0,
                           "key column " + columns[k] + " has " + std::to_string(keys[k].size()) +
                               " keys for " + std::to_string(samples) + " rotations");
  std::map<std::vector<std::string>, std::uint32_t> index;
  g.of_sample.resize(samples);
  std::vector<std::string> key(keys.size());
  for (std::size_t i = 0; i < samples; ++i) {
    for (std::size_t k = 0; k < keys.size(); ++k) key[k] = keys[k][i];
    const auto [at, added] = index.emplace(key, static_cast<std::uint32_t>(g.keys.size()));
    if (added) g.keys.push_back(key);
    g.of_sample[i] = at->second;
  }
  g.missing.assign(g.keys.size(), 0);
  g.invalid.assign(g.keys.size(), 0);
  return g;
}

request::GroupedAnalysis grouped(const request::AnalysisRequest& req, io::ReadResult input,
                                 const request::AnalysisControl& control) {
  request::GroupedAnalysis a;
  a.confidence = request::confidence_options(req.confidence);
  request::GroupSink sink;
  sink.group = [&](std::size_t, request::GroupResult&& g) { a.groups.push_back(std::move(g)); };
  a.input = request::analyse_groups(req, std::move(input), control, sink);
  return a;
}

}  // namespace

py::dict average_groups_path(const std::string& path, const py::dict& options) {
  request::AnalysisRequest req;
  req.path = path;
  apply_options(req, options, kAllGroups);
  request::method_ids(req.methods);
  nlohmann::json doc;
  std::vector<std::string> warnings;
  run_interruptible(true, [&](const std::atomic<bool>& cancel,
                              const std::function<void()>& checkpoint) {
    const request::GroupedAnalysis a = request::analyse_groups(req, control_of(cancel, checkpoint));
    doc = grouped_results_to_json(a, request::selection_text(req.selection));
    warnings = a.input.warnings;
  });
  return document(doc, warnings);
}

py::dict average_groups_array(const py::array& rotations, const py::object& weights,
                              const std::vector<std::string>& columns,
                              const std::vector<std::vector<std::string>>& keys,
                              const py::dict& options) {
  request::AnalysisRequest req;
  apply_options(req, options, kAllGroups);
  check_array_read_options(req.read);
  request::method_ids(req.methods);
  const ArrayInput in = array_input(rotations, weights);
  nlohmann::json doc;
  std::vector<std::string> warnings;
  run_interruptible(true,
                    [&](const std::atomic<bool>& cancel, const std::function<void()>& checkpoint) {
                      io::ReadResult input = read_array(in, req.read, cancel);
                      input.groups = row_groups(columns, keys, input.set.size());
                      const request::GroupedAnalysis a =
                          grouped(req, std::move(input), control_of(cancel, checkpoint));
                      doc = grouped_results_to_json(a, request::selection_text(req.selection));
                      warnings = a.input.warnings;
                    });
  return document(doc, warnings);
}

}  // namespace rotavg::python
