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

Analysis analyse(const AnalysisRequest& request, const AnalysisControl& control) {
  const std::vector<std::string> ids = method_ids(request.methods);
  Analysis a;
  a.confidence = confidence_options(request.confidence);
  io::ReadControl read;
  read.progress = control.read_progress;
  read.cancel = control.cancel;
  a.input = io::read_rotations(request.path, request.read, read);
  if (a.input.set.size() == 0) throw std::invalid_argument(a.input.path + ": no rotations");
  if (request.selection.active()) a.selection = select(request.selection, a.input.set);
  const RotationSet& set = a.set();

  SolverOptions solver;
  solver.max_iterations = request.methods.max_iterations;
  solver.cancel = control.cancel;
  std::size_t done = 0;
  if (control.method_progress) control.method_progress(0.0);
  a.results = average_all(ids, set, solver, [&](const MethodResult&) {
    if (control.method_progress) control.method_progress(double(++done) / double(ids.size()));
  });
  if (control.cancel && control.cancel->load()) throw Cancelled();
  if (a.confidence) add_confidence(a.results, set, *a.confidence, solver);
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
