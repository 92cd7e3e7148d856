// The one way the window runs work off the GUI thread: a Job<T> runs a
// function on Qt's thread pool with a cancel flag, and hands its outcome back
// on the GUI thread. A run asked for while one is going supersedes it: the
// running one is cancelled, its outcome is marked superseded, and only the
// latest waiting run starts next. Cancelling anything throws the one
// rotavg::Cancelled (core/cancelled.hpp), which is the outcome's `cancelled`.
#pragma once

#include <QFutureWatcher>
#include <QObject>
#include <QString>
#include <QtConcurrent/QtConcurrentRun>
#include <atomic>
#include <exception>
#include <functional>
#include <memory>
#include <optional>

#include "rotavg/core/cancelled.hpp"

namespace rotavg::widgets {

template <typename T>
struct JobOutcome {
  std::optional<T> value;    // the work's result, unless it threw
  std::exception_ptr error;  // what it threw, other than Cancelled
  bool cancelled = false;    // Cancelled was thrown, or the flag was set
  bool superseded = false;   // a newer run is waiting: the outcome is stale

  // The error's text ("" without one).
  QString message() const {
    if (!error) return {};
    try {
      std::rethrow_exception(error);
    } catch (const std::exception& e) {
      return QString::fromStdString(e.what());
    } catch (...) {
      return QStringLiteral("unknown error");
    }
  }
};

template <typename T>
class Job {
 public:
  using Work = std::function<T(const std::atomic<bool>& cancel)>;
  using Done = std::function<void(JobOutcome<T>)>;

  // `done` runs on `context`'s thread for every run that ends.
  Job(QObject* context, Done done) : context_(context), done_(std::move(done)) {}
  ~Job() { cancel_and_wait(); }
  Job(const Job&) = delete;
  Job& operator=(const Job&) = delete;

  void run(Work work) {
    if (running_) {  // superseded: stop it, run the latest after it
      queued_ = std::move(work);
      cancel();
      return;
    }
    running_ = std::make_unique<Running>();
    QObject::connect(running_->watcher, &QFutureWatcher<JobOutcome<T>>::finished, context_,
                     [this] { on_finished(); });
    running_->watcher->setFuture(
        QtConcurrent::run([work = std::move(work), cancel = running_->cancel] {
          JobOutcome<T> out;
          try {
            out.value = work(*cancel);
          } catch (const Cancelled&) {
            out.cancelled = true;
          } catch (...) {
            out.error = std::current_exception();
          }
          if (cancel->load()) out.cancelled = true;
          return out;
        }));
  }
  bool busy() const { return running_ != nullptr; }
  bool cancelling() const { return running_ && running_->cancel->load(); }
  // Asks the running work to stop (the flag its loops check).
  void cancel() {
    if (running_) running_->cancel->store(true);
  }
  // Drops what is waiting, cancels and waits until the worker has stopped;
  // no outcome is delivered for it.
  void cancel_and_wait() {
    queued_.reset();
    if (!running_) return;
    running_->cancel->store(true);
    running_->watcher->disconnect();
    running_->watcher->waitForFinished();
    running_.reset();
  }

 private:
  struct Running {
    std::shared_ptr<std::atomic<bool>> cancel = std::make_shared<std::atomic<bool>>(false);
    // Deleted later: it is the sender of the finished() being handled.
    QFutureWatcher<JobOutcome<T>>* watcher = new QFutureWatcher<JobOutcome<T>>;
    ~Running() { watcher->deleteLater(); }
  };

  void on_finished() {
    JobOutcome<T> out = running_->watcher->result();
    // A cancel that came after the work ended, before this delivery, counts too.
    if (running_->cancel->load()) out.cancelled = true;
    running_.reset();
    out.superseded = queued_.has_value();
    done_(std::move(out));
    if (queued_) {
      Work next = std::move(*queued_);
      queued_.reset();
      run(std::move(next));
    }
  }

  QObject* context_;
  Done done_;
  std::unique_ptr<Running> running_;
  std::optional<Work> queued_;
};

}  // namespace rotavg::widgets
