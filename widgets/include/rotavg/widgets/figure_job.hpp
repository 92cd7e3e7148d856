// Export Figure off the GUI thread, with Cancel. The data set is written to a
// private temporary folder (a worker thread), `rotavg-render` draws the figure
// there in a process of its own, and the file is copied into place through
// io::OutputFile (a worker thread). A child process rather than a thread:
// VTK's text renderer and GL function tables are process-wide and the view
// draws with them on the GUI thread; the headless OSMesa backend must stay out
// of the GUI process (render/osmesa.hpp); and a process can be stopped at once
// and gives back the memory a big vector figure takes (GBs for 10^6 points).
#pragma once

#include <QObject>
#include <QString>
#include <atomic>
#include <memory>

#include "rotavg/widgets/dataset.hpp"
#include "rotavg/widgets/job.hpp"
#include "rotavg/widgets/render_command_line.hpp"

class QProcess;
class QTemporaryDir;

namespace rotavg::widgets {

class FigureJob : public QObject {
  Q_OBJECT
 public:
  explicit FigureJob(QObject* parent = nullptr);
  ~FigureJob() override;  // cancels a running export and waits for its worker

  // Starts writing `path`. The caller has checked the path
  // (io::check_output_path). One export at a time.
  void start(const QString& path, std::shared_ptr<const Dataset> data,
             const FigureRequest& request);
  bool busy() const { return stage_ != Stage::idle; }
  // Stops the export; nothing is written and nothing is left behind.
  void cancel();

 signals:
  // "Preparing the data…", "Drawing the figure…", "Saving…".
  void step_changed(const QString& text);
  // The export is over: exactly one of these, after which busy() is false.
  void done(const QString& path);
  void failed(const QString& path, const QString& reason);
  void cancelled();

 private:
  enum class Stage { idle, preparing, drawing, saving };
  void prepared(const JobOutcome<bool>& outcome);
  void draw();
  void save();
  void saved(const JobOutcome<bool>& outcome);
  void finish();  // back to idle, the temporary folder removed

  Stage stage_ = Stage::idle;
  QString path_;
  QString figure_;  // the child's output, in tmp_
  FigureRequest request_;
  std::unique_ptr<QTemporaryDir> tmp_;
  QProcess* process_ = nullptr;
  bool cancelled_ = false;  // this export was cancelled (the worker or the child)
  // The two worker steps (writing the data, copying the figure into place),
  // run as the window runs all its work (job.hpp).
  Job<bool> worker_;
};

}  // namespace rotavg::widgets
