#include "rotavg/widgets/subset_job.hpp"

#include <QFutureWatcher>
#include <QtConcurrent/QtConcurrentRun>
#include <algorithm>
#include <atomic>

#include "rotavg/core/confidence.hpp"
#include "rotavg/core/selection.hpp"
#include "rotavg/widgets/loader.hpp"
#include "rotavg/widgets/subset_model.hpp"

namespace rotavg::widgets {

namespace {
struct Outcome {
  std::shared_ptr<const SubsetOutcome> results;
  QString error;
  bool cancelled = false;
};
}  // namespace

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

struct SubsetJob::Running {
  std::vector<bool> included;
  std::shared_ptr<std::atomic<bool>> cancel = std::make_shared<std::atomic<bool>>(false);
  // Deleted later: it is the sender of the finished() being handled.
  QFutureWatcher<Outcome>* watcher = new QFutureWatcher<Outcome>;
  ~Running() { watcher->deleteLater(); }
};

SubsetJob::SubsetJob(QObject* parent) : QObject(parent) { setObjectName("subset_job"); }

SubsetJob::~SubsetJob() { cancel_and_wait(); }

void SubsetJob::run(SubsetRequest request) {
  if (running_) {  // superseded: stop it, run the latest request after it
    queued_ = std::move(request);
    running_->cancel->store(true);
    return;
  }
  running_ = std::make_unique<Running>();
  running_->included = request.included;
  connect(running_->watcher, &QFutureWatcher<Outcome>::finished, this, &SubsetJob::on_finished);
  running_->watcher->setFuture(QtConcurrent::run([request = std::move(request),
                                                  cancel = running_->cancel] {
    Outcome out;
    try {
      out.results = std::make_shared<const SubsetOutcome>(average_subset(request, cancel.get()));
    } catch (const Cancelled&) {
      out.cancelled = true;
    } catch (const std::exception& e) {
      out.error = QString::fromStdString(e.what());
    }
    if (cancel->load()) out.cancelled = true;
    return out;
  }));
}

void SubsetJob::cancel_and_wait() {
  queued_.reset();
  if (!running_) return;
  running_->cancel->store(true);
  running_->watcher->waitForFinished();
}

void SubsetJob::on_finished() {
  const Outcome out = running_->watcher->result();
  const std::vector<bool> included = std::move(running_->included);
  running_.reset();
  if (queued_) {
    SubsetRequest next = std::move(*queued_);
    queued_.reset();
    run(std::move(next));
    return;  // this result is stale
  }
  if (out.cancelled) return;
  if (!out.error.isEmpty())
    emit failed(out.error);
  else
    emit ready(out.results, included);
}

}  // namespace rotavg::widgets
