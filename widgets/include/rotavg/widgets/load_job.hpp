// Opening a data set off the GUI thread: the core reader (io::read_rotations,
// as `rotavg average` reads), every averaging method, and the scene built
// from them, with progress and Cancel. One job at a time: a request made while
// one runs cancels it and waits its turn (only the latest request is kept).
#pragma once

#include <QObject>
#include <QString>
#include <memory>
#include <optional>
#include <utility>

#include "rotavg/core/io/read_rotations.hpp"
#include "rotavg/render/scene.hpp"
#include "rotavg/widgets/dataset.hpp"
#include "rotavg/widgets/job.hpp"

class QTimer;

namespace rotavg::widgets {

class LoadJob : public QObject {
  Q_OBJECT
 public:
  explicit LoadJob(QObject* parent = nullptr);
  ~LoadJob() override;  // cancels a running job and waits for it

  void run(const QString& path, const io::ReadOptions& options = {});
  // Sets of at least this many samples have their points drawn first (points_ready).
  static constexpr std::size_t kPointsFirst = 50000;
  bool busy() const;
  // Asks the running job to stop (reading and the iterations of every method).
  void cancel();
  // Cancels and waits until the worker has stopped (closing the window).
  void cancel_and_wait();

 signals:
  void started(const QString& path);
  void progress_changed(int percent);
  // "Loading FILE…", "Computing the averages…", "Cancelling…".
  void status_changed(const QString& text);
  void cancelling();
  // The job is over (emitted before loaded, failed or cancelled).
  void finished();
  // `scene` already holds the data (built off the GUI thread).
  void loaded(const std::shared_ptr<rotavg::widgets::Dataset>& data,
              const std::shared_ptr<rotavg::render::Scene>& scene, const QString& path,
              const rotavg::io::ReadOptions& options);
  void failed(const QString& path, const QString& message);
  // The file fits more than one format (io::FormatNeeded): ask, don't fail.
  void format_needed(const QString& path, const rotavg::io::ReadOptions& options,
                     const QString& message);
  void cancelled();
  // A large set's points, read and in `scene` (no averages), while the
  // averages are computed: loaded, cancelled or failed follows.
  void points_ready(const std::shared_ptr<rotavg::render::Scene>& scene,
                    const std::shared_ptr<const rotavg::RotationSet>& set, const QString& path);

 private:
  struct Current;

 public:
  struct Loaded;  // the worker's result: the data set and its scene

 private:
  void poll();
  void on_finished(JobOutcome<Loaded> out);

  std::unique_ptr<Job<Loaded>> job_;
  std::unique_ptr<Current> current_;
  std::optional<std::pair<QString, io::ReadOptions>> queued_;
  QTimer* poll_timer_ = nullptr;
  int percent_ = 0;
};

}  // namespace rotavg::widgets
