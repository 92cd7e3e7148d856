#include "rotavg/widgets/subset_job.hpp"

#include <algorithm>
#include <atomic>

#include "rotavg/core/confidence.hpp"
#include "rotavg/core/selection.hpp"
#include "rotavg/widgets/loader.hpp"
#include "rotavg/widgets/subset_model.hpp"

namespace rotavg::widgets {

SubsetOutcome average_subset(const SubsetRequest& r, const std::atomic<bool>* cancel) {
  const RotationSet& all = r.data->input.set;
  const bool whole = std::all_of(r.included.begin(), r.included.end(), [](bool b) { return b; });
  std::optional<SelectionResult> chosen;
  if (!whole) {
    SampleSelection selection;
    selection.excluded = r.included;
    selection.excluded.flip();
    chosen = select_samples(all, selection);  // throws for an empty subset
  }
  const RotationSet& set = chosen ? chosen->subset : all;
  std::vector<MethodResult> results;
  if (whole) {
    results = r.data->results;  // computed with the data set
  } else {
    std::vector<std::string> ids;
    for (const MethodResult& m : r.data->results) ids.push_back(m.id);
    results = compute_methods(ids, set, cancel);
  }
  if (r.confidence_level) {
    ConfidenceOptions options;
    options.level = *r.confidence_level;
    add_confidence(results, set, options);
  }
  SubsetOutcome out;
  if (whole) {
    out.flags = r.data->outliers;
    out.flags_note = r.data->outliers_note;
    if (!r.data->flagged)
      out.flags = outlier_flags_of(all, results, SubsetModel::kOutlierLevel, out.flags_note);
  } else {
    out.flags = outlier_flags_of(set, results, SubsetModel::kOutlierLevel, out.flags_note);
    if (out.flags) out.flags = flags_of_whole_set(*out.flags, chosen->index, all.size());
  }
  out.results = std::move(results);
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
