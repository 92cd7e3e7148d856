#include "rotavg/widgets/load_job.hpp"

#include <QFileInfo>
#include <QTimer>
#include <atomic>
#include <cmath>
#include <mutex>

#include "rotavg/core/request/analyse.hpp"
#include "rotavg/widgets/loader.hpp"
#include "rotavg/widgets/subset_model.hpp"

namespace rotavg::widgets {

namespace {

// Every method of the catalogue, axis fits too ("all" leaves them out).
std::string all_method_ids() {
  std::string ids;
  for (const auto& m : method_catalog()) ids += (ids.empty() ? "" : ",") + m.id;
  return ids;
}

// A large set's points, handed from the worker to the GUI thread (poll).
struct PointsFirst {
  std::mutex mutex;
  std::shared_ptr<render::Scene> scene;  // taken by poll()
  std::shared_ptr<const RotationSet> set;
};

}  // namespace

struct LoadJob::Loaded {
  std::shared_ptr<Dataset> data;
  std::shared_ptr<render::Scene> scene;  // data already set, built off the GUI thread
};

namespace {
// Reads, averages and builds the scene; throws io::FormatNeeded, Cancelled, ...
LoadJob::Loaded load(const std::string& path, const io::ReadOptions& options,
                     const std::atomic<bool>* cancel, std::atomic<int>* permille,
                     std::atomic<int>* stage, PointsFirst* points) {
  LoadJob::Loaded out;
  {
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
    // Every method and the outlier flags, as `rotavg average --methods all,hinge-axis`
    // analyses the read set (request::analyse_set: the axes it cannot trust, the caveats).
    request::AnalysisRequest req;
    req.methods.methods = all_method_ids();
    req.selection.outlier_level = SubsetModel::kOutlierLevel;
    request::AnalysisControl run;
    run.cancel = cancel;
    run.flag_outliers = true;
    run.method_progress = [&](double f) { permille->store(700 + int(std::lround(280 * f))); };
    request::SetAnalysis a = request::analyse_set(req, data->input.set, run);
    request::add_input_caveats(data->input, a.results);
    data->results = std::move(a.results);
    data->outliers = std::move(a.outliers);
    if (!a.no_outliers.empty()) data->outliers_note = "no outlier flags: " + a.no_outliers;
    data->flagged = true;
    out.scene->set_results(data->results);
    permille->store(1000);
    out.data = std::move(data);
  }
  return out;
}
}  // namespace

// What one run shares with poll(): the file and how far the worker is.
struct LoadJob::Current {
  QString path;
  io::ReadOptions options;
  std::shared_ptr<std::atomic<int>> permille = std::make_shared<std::atomic<int>>(0);
  std::shared_ptr<std::atomic<int>> stage = std::make_shared<std::atomic<int>>(0);
  std::shared_ptr<PointsFirst> points = std::make_shared<PointsFirst>();
};

LoadJob::LoadJob(QObject* parent)
    : QObject(parent), job_(std::make_unique<Job<Loaded>>(this, [this](JobOutcome<Loaded> out) {
        on_finished(std::move(out));
      })) {
  setObjectName("load_job");
  poll_timer_ = new QTimer(this);
  poll_timer_->setInterval(40);
  connect(poll_timer_, &QTimer::timeout, this, &LoadJob::poll);
}

LoadJob::~LoadJob() { cancel_and_wait(); }

bool LoadJob::busy() const { return job_->busy(); }

void LoadJob::run(const QString& path, const io::ReadOptions& options) {
  if (job_->busy()) {
    // One job at a time: stop the current one, then open this.
    queued_ = {path, options};
    cancel();
    return;
  }
  current_ = std::make_unique<Current>();
  current_->path = path;
  current_->options = options;
  job_->run([p = path.toStdString(), options, permille = current_->permille,
             stage = current_->stage, points = current_->points](const std::atomic<bool>& cancel) {
    return load(p, options, &cancel, permille.get(), stage.get(), points.get());
  });
  percent_ = 0;
  emit started(path);
  emit status_changed(tr("Loading %1…").arg(QFileInfo(path).fileName()));
  poll_timer_->start();
}

void LoadJob::cancel() {
  if (!job_->busy()) return;
  job_->cancel();
  emit cancelling();
  emit status_changed(tr("Cancelling…"));
}

void LoadJob::cancel_and_wait() {
  queued_.reset();
  job_->cancel_and_wait();
  poll_timer_->stop();
  current_.reset();
}

void LoadJob::poll() {
  if (!current_) return;
  const int pct = current_->permille->load() / 10;
  if (pct != percent_) {
    percent_ = pct;
    emit progress_changed(pct);
  }
  const bool cancelling = job_->cancelling();
  if (!cancelling) {
    emit status_changed(current_->stage->load() == 0
                            ? tr("Loading %1…").arg(QFileInfo(current_->path).fileName())
                            : tr("Computing the averages…"));
  }
  std::shared_ptr<render::Scene> scene;
  std::shared_ptr<const RotationSet> set;
  {
    const std::lock_guard<std::mutex> lock(current_->points->mutex);
    scene = std::move(current_->points->scene);
    set = current_->points->set;
  }
  if (scene && !cancelling) emit points_ready(scene, set, current_->path);
}

void LoadJob::on_finished(JobOutcome<Loaded> out) {
  poll_timer_->stop();
  const QString path = current_->path;
  const io::ReadOptions options = current_->options;
  current_.reset();
  emit finished();
  bool needs_format = false;
  if (out.error) {
    try {
      std::rethrow_exception(out.error);
    } catch (const io::FormatNeeded&) {  // the user chooses the format
      needs_format = true;
    } catch (...) {
    }
  }
  if (out.cancelled) {
    emit cancelled();
  } else if (needs_format) {
    emit format_needed(path, options, out.message());
  } else if (out.error) {
    emit failed(path, out.message());
  } else {
    percent_ = 100;
    emit progress_changed(100);
    emit loaded(out.value->data, out.value->scene, path, options);
  }
  if (queued_) {
    auto [p, o] = *queued_;
    queued_.reset();
    run(p, o);
  }
}

}  // namespace rotavg::widgets
