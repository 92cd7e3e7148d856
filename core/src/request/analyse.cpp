#include "rotavg/core/request/analyse.hpp"

#include "rotavg/core/axis_trust.hpp"
#include "rotavg/core/cancelled.hpp"
#include "rotavg/core/request/select.hpp"

namespace rotavg::request {

std::vector<std::string> method_ids(const MethodsRequest& m) {
  if (m.methods.empty() || m.methods == "none") return {};
  return parse_method_list(m.methods);
}

std::optional<ConfidenceOptions> confidence_options(const ConfidenceRequest& c) {
  if (!c.level) return std::nullopt;
  ConfidenceOptions conf;
  conf.level = *c.level;
  if (c.bootstrap) {
    conf.kind = ConfidenceKind::bootstrap;
    conf.replicates = *c.bootstrap;
  }
  conf.seed = c.seed;
  return conf;
}

std::optional<OutlierFlags> Analysis::outliers_by_row() const {
  if (!selection || !outliers) return outliers;
  return flags_of_whole_set(*outliers, selection->index, input.set.size());
}

Analysis analyse(const AnalysisRequest& request, const AnalysisControl& control) {
  method_ids(request.methods);  // an unknown id fails before the read
  io::ReadControl read;
  read.progress = control.read_progress;
  read.cancel = control.cancel;
  return analyse(request, io::read_rotations(request.path, request.read, read), control);
}

Analysis analyse(const AnalysisRequest& request, io::ReadResult input,
                 const AnalysisControl& control) {
  Analysis a;
  a.confidence = confidence_options(request.confidence);
  a.input = std::move(input);
  if (a.input.set.size() == 0) throw std::invalid_argument(a.input.path + ": no rotations");
  static_cast<SetAnalysis&>(a) = analyse_set(request, a.input.set, control);
  add_input_caveats(a.input, a.results);
  return a;
}

void add_input_caveats(const io::ReadResult& input, std::vector<MethodResult>& results) {
  if (!input.markers || input.markers->nonrigid.empty()) return;  // --allow-nonrigid
  for (MethodResult& r : results) {
    if (r.status == Status::failed) continue;
    r.warnings.push_back(input.markers->nonrigid);
    r.message += (r.message.empty() ? "" : "; ") + input.markers->nonrigid;
  }
}

SetAnalysis analyse_set(const AnalysisRequest& request, const RotationSet& all,
                        const AnalysisControl& control) {
  const std::vector<std::string> ids = method_ids(request.methods);
  const std::optional<ConfidenceOptions> confidence = confidence_options(request.confidence);
  SetAnalysis a;
  if (request.selection.active()) a.selection = select(request.selection, all);
  const RotationSet& set = a.selection ? a.selection->subset : all;

  SolverOptions solver;
  solver.max_iterations = request.methods.max_iterations;
  solver.cancel = control.cancel;
  std::size_t done = 0;
  if (control.method_progress) control.method_progress(0.0);
  a.results = average_all(ids, set, solver, [&](const MethodResult&) {
    if (control.method_progress) control.method_progress(double(++done) / double(ids.size()));
  });
  if (control.cancel && control.cancel->load()) throw Cancelled();
  if (confidence) add_confidence(a.results, set, *confidence, solver);
  mark_undefined_axes(a.results, set);  // no axis without a rotation
  a.dispersion = set_dispersion(set, a.results);
  // Flags about ri-trim: free when it was computed; otherwise only when asked for.
  a.outliers_wanted = find_result(a.results, "ri-trim") || control.flag_outliers ||
                      request.selection.outlier_level.has_value();
  if (a.outliers_wanted) {
    try {
      a.outliers = flag_outliers(set, request.selection.level(), solver, a.results);
    } catch (const std::runtime_error& e) {  // ri-trim failed
      a.no_outliers = e.what();
    }
  }
  if (control.cancel && control.cancel->load()) throw Cancelled();
  return a;
}

}  // namespace rotavg::request
