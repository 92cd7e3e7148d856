#include "rotavg/widgets/subset_job.hpp"

#include <algorithm>
#include <atomic>

#include "rotavg/core/confidence.hpp"
#include "rotavg/core/request/analyse.hpp"
#include "rotavg/core/selection.hpp"
#include "rotavg/widgets/subset_model.hpp"

namespace rotavg::widgets {

namespace {

// The data set's own results (every sample kept), with the regions asked for.
SubsetOutcome whole_set(const SubsetRequest& r) {
  SubsetOutcome out;
  out.results = r.data->results;  // computed with the data set
  if (r.confidence_level) {
    ConfidenceOptions options;
    options.level = *r.confidence_level;
    add_confidence(out.results, r.data->input.set, options);
  }
  out.flags = r.data->outliers;
  out.flags_note = r.data->outliers_note;
  if (!r.data->flagged)
    out.flags = outlier_flags_of(r.data->input.set, out.results, SubsetModel::kOutlierLevel,
                                 out.flags_note);
  return out;
}

}  // namespace

SubsetOutcome average_subset(const SubsetRequest& r, const std::atomic<bool>* cancel) {
  if (std::all_of(r.included.begin(), r.included.end(), [](bool b) { return b; }))
    return whole_set(r);
  // The kept samples analysed as `rotavg average --exclude-rows ...` analyses
  // them (request::analyse_set: its methods, regions, flags and trusted axes).
  request::AnalysisRequest req;
  for (const MethodResult& m : r.data->results)
    req.methods.methods += (req.methods.methods.empty() ? "" : ",") + m.id;
  if (req.methods.methods.empty()) req.methods.methods = "none";
  req.selection = request::selection_keeping(r.included);  // select() refuses an empty one
  req.selection.outlier_level = SubsetModel::kOutlierLevel;
  req.confidence.level = r.confidence_level;
  request::AnalysisControl control;
  control.cancel = cancel;
  control.flag_outliers = true;
  request::SetAnalysis a = request::analyse_set(req, r.data->input.set, control);
  request::add_input_caveats(r.data->input, a.results);
  SubsetOutcome out;
  out.results = std::move(a.results);
  if (a.outliers && a.selection)  // by the data set's rows, as the window shows them
    out.flags = flags_of_whole_set(*a.outliers, a.selection->index, r.included.size());
  else if (!a.no_outliers.empty())
    out.flags_note = "no outlier flags: " + a.no_outliers;
  return out;
}

SubsetJob::SubsetJob(QObject* parent)
    : QObject(parent), job_(std::make_unique<Job<Averaged>>(this, [this](JobOutcome<Averaged> out) {
        on_finished(std::move(out));
      })) {
  setObjectName("subset_job");
}

SubsetJob::~SubsetJob() { cancel_and_wait(); }

bool SubsetJob::busy() const { return job_->busy(); }

void SubsetJob::run(SubsetRequest request) {
  job_->run([request = std::move(request)](const std::atomic<bool>& cancel) {
    Averaged out;
    out.included = request.included;
    out.results = std::make_shared<const SubsetOutcome>(average_subset(request, &cancel));
    return out;
  });
}

void SubsetJob::cancel_and_wait() { job_->cancel_and_wait(); }

void SubsetJob::on_finished(JobOutcome<Averaged> out) {
  if (out.superseded || out.cancelled) return;  // stale, or stopped on purpose
  if (out.error)
    emit failed(out.message());
  else
    emit ready(out.value->results, out.value->included);
}

}  // namespace rotavg::widgets
