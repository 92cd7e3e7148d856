// Averaging the active subset off the GUI thread: every method on the
// samples the subset keeps (the data set's own results when it keeps them
// all), and the confidence regions when the methods panel has them on. A
// newer request supersedes an older one: the running job is cancelled (its
// result dropped) and only the latest waiting request runs next.
#pragma once

#include <QObject>
#include <atomic>
#include <memory>
#include <optional>
#include <vector>

#include "rotavg/widgets/dataset.hpp"
#include "rotavg/widgets/job.hpp"

namespace rotavg::widgets {

struct SubsetRequest {
  std::shared_ptr<const Dataset> data;
  std::vector<bool> included;              // one per sample
  std::optional<double> confidence_level;  // regions (asymptotic) at this level
};

// What a subset's job gives: its results and the outlier flags of the samples it
// keeps (as `rotavg average` flags that selection), spread over the whole set.
struct SubsetOutcome {
  std::vector<MethodResult> results;
  std::optional<OutlierFlags> flags;  // none: ri-trim failed (why: flags_note)
  std::string flags_note;
};

// The work itself, on the calling thread; `cancel` (may be null) stops the
// iterations and then this throws Cancelled (loader.hpp).
SubsetOutcome average_subset(const SubsetRequest& request,
                             const std::atomic<bool>* cancel = nullptr);

class SubsetJob : public QObject {
  Q_OBJECT
 public:
  explicit SubsetJob(QObject* parent = nullptr);
  ~SubsetJob() override;  // cancels a running job and waits for it

  void run(SubsetRequest request);
  bool busy() const;
  void cancel_and_wait();

 signals:
  // The results of `request` (the latest asked for).
  void ready(const std::shared_ptr<const rotavg::widgets::SubsetOutcome>& outcome,
             const std::vector<bool>& included);
  void failed(const QString& message);

 private:
  struct Averaged {
    std::shared_ptr<const SubsetOutcome> results;
    std::vector<bool> included;
  };
  void on_finished(JobOutcome<Averaged> out);
  std::unique_ptr<Job<Averaged>> job_;
};

}  // namespace rotavg::widgets
