#include "rotavg/widgets/load_job.hpp"

#include <QFileInfo>
#include <QFutureWatcher>
#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>
#include <atomic>
#include <cmath>
#include <mutex>

#include "rotavg/widgets/loader.hpp"
#include "rotavg/widgets/subset_model.hpp"

namespace rotavg::widgets {

namespace {
struct Outcome {
  std::shared_ptr<Dataset> data;
  std::shared_ptr<render::Scene> scene;  // data already set, built off the GUI thread
  QString error;
  bool format_needed = false;  // io::FormatNeeded: the user chooses the format
  bool cancelled = false;
};

std::vector<std::string> all_method_ids() {
  std::vector<std::string> ids;
  for (const auto& m : method_catalog()) ids.push_back(m.id);
  return ids;
}

// A large set's points, handed from the worker to the GUI thread (poll).
struct PointsFirst {
  std::mutex mutex;
  std::shared_ptr<render::Scene> scene;  // taken by poll()
  std::shared_ptr<const RotationSet> set;
};

Outcome load(const std::string& path, const io::ReadOptions& options,
             const std::atomic<bool>* cancel, std::atomic<int>* permille, std::atomic<int>* stage,
             PointsFirst* points) {
  Outcome out;
  try {
    auto data = std::make_shared<Dataset>();
    data->options = options;
    // Loading is 70 % of the bar, the methods the rest.
    io::ReadControl control;  // the core reader, as `rotavg average` reads
    control.cancel = cancel;
    control.progress = [&](double f) { permille->store(int(std::lround(700 * f))); };
    data->input = io::read_rotations(path, options, control);
    stage->store(1);
    // VTK objects without GL: safe to prepare here; only drawing is on the GUI thread.
    out.scene = std::make_shared<render::Scene>();
    out.scene->set_data(data->input.set, {});
    if (data->input.set.size() >= LoadJob::kPointsFirst) {
      // The data set is not changed from here on: its points can be shown
      // meanwhile, by a copy of the scene that shares their geometry (neither
      // scene changes it; the results come to the other below).
      std::shared_ptr<render::Scene> scene = out.scene->clone();
      const std::lock_guard<std::mutex> lock(points->mutex);
      points->scene = std::move(scene);
      points->set = std::shared_ptr<const RotationSet>(data, &data->input.set);
    }
    data->results = compute_methods(all_method_ids(), data->input.set, cancel, [&](double f) {
      permille->store(700 + int(std::lround(280 * f)));
    });
    out.scene->set_results(data->results);
    flag_dataset_outliers(*data, SubsetModel::kOutlierLevel);  // not on the GUI thread
    permille->store(1000);
    out.data = std::move(data);
  } catch (const Cancelled&) {  // reading or averaging: one outcome
    out.cancelled = true;
  } catch (const io::FormatNeeded& e) {
    out.error = QString::fromStdString(e.what());
    out.format_needed = true;
  } catch (const std::exception& e) {
    out.error = QString::fromStdString(e.what());
  }
  return out;
}
}  // namespace

struct LoadJob::Job {
  QString path;
  io::ReadOptions options;
  std::shared_ptr<std::atomic<bool>> cancel = std::make_shared<std::atomic<bool>>(false);
  std::shared_ptr<std::atomic<int>> permille = std::make_shared<std::atomic<int>>(0);
  std::shared_ptr<std::atomic<int>> stage = std::make_shared<std::atomic<int>>(0);
  std::shared_ptr<PointsFirst> points = std::make_shared<PointsFirst>();
  // Deleted later: it is the sender of the finished() being handled.
  QFutureWatcher<Outcome>* watcher = new QFutureWatcher<Outcome>;
  ~Job() { watcher->deleteLater(); }
};

LoadJob::LoadJob(QObject* parent) : QObject(parent) {
  setObjectName("load_job");
  poll_timer_ = new QTimer(this);
  poll_timer_->setInterval(40);
  connect(poll_timer_, &QTimer::timeout, this, &LoadJob::poll);
}

LoadJob::~LoadJob() { cancel_and_wait(); }

void LoadJob::run(const QString& path, const io::ReadOptions& options) {
  if (job_) {
    // One job at a time: stop the current one, then open this.
    queued_ = {path, options};
    cancel();
    return;
  }
  job_ = std::make_unique<Job>();
  job_->path = path;
  job_->options = options;
  connect(job_->watcher, &QFutureWatcher<Outcome>::finished, this, &LoadJob::on_finished);
  job_->watcher->setFuture(
      QtConcurrent::run([p = path.toStdString(), options, cancel = job_->cancel,
                         permille = job_->permille, stage = job_->stage, points = job_->points] {
        return load(p, options, cancel.get(), permille.get(), stage.get(), points.get());
      }));
  percent_ = 0;
  emit started(path);
  emit status_changed(tr("Loading %1…").arg(QFileInfo(path).fileName()));
  poll_timer_->start();
}

void LoadJob::cancel() {
  if (!job_) return;
  job_->cancel->store(true);
  emit cancelling();
  emit status_changed(tr("Cancelling…"));
}

void LoadJob::cancel_and_wait() {
  if (!job_) return;
  job_->cancel->store(true);
  job_->watcher->waitForFinished();
}

void LoadJob::poll() {
  if (!job_) return;
  const int pct = job_->permille->load() / 10;
  if (pct != percent_) {
    percent_ = pct;
    emit progress_changed(pct);
  }
  if (!job_->cancel->load()) {
    emit status_changed(job_->stage->load() == 0
                            ? tr("Loading %1…").arg(QFileInfo(job_->path).fileName())
                            : tr("Computing the averages…"));
  }
  std::shared_ptr<render::Scene> scene;
  std::shared_ptr<const RotationSet> set;
  {
    const std::lock_guard<std::mutex> lock(job_->points->mutex);
    scene = std::move(job_->points->scene);
    set = job_->points->set;
  }
  if (scene && !job_->cancel->load()) emit points_ready(scene, set, job_->path);
}

void LoadJob::on_finished() {
  poll_timer_->stop();
  Outcome out = job_->watcher->result();
  const QString path = job_->path;
  const io::ReadOptions options = job_->options;
  job_.reset();
  emit finished();
  if (out.cancelled) {
    emit cancelled();
  } else if (out.format_needed) {
    emit format_needed(path, options, out.error);
  } else if (!out.error.isEmpty()) {
    emit failed(path, out.error);
  } else {
    percent_ = 100;
    emit progress_changed(100);
    emit loaded(out.data, out.scene, path, options);
  }
  if (queued_) {
    auto [p, o] = *queued_;
    queued_.reset();
    run(p, o);
  }
}

}  // namespace rotavg::widgets
