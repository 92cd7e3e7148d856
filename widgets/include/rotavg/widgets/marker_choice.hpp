// When the window opens a marker file (C3D, TRC, marker CSV) without --markers, and the
// file holds more than one candidate cluster (or one, and a fit of all its
// markers that the rigidity check refuses), the marker chooser asks which segment to fit; the
// answer is remembered per file (QSettings "marker_choice/..."), as the recent files remember a
// format. Reading the file and surveying its markers run on a Job (off the GUI thread).
#pragma once

#include <QObject>
#include <QString>
#include <memory>
#include <optional>

#include "rotavg/core/io/read_rotations.hpp"
#include "rotavg/core/markers_survey.hpp"
#include "rotavg/widgets/dataset.hpp"
#include "rotavg/widgets/job.hpp"

class QWidget;

namespace rotavg::widgets {

// What the survey job hands back: the file's markers, their survey, and
// whether to ask.
struct MarkerSurveyed {
  MarkerTrajectories data;
  MarkerSurvey survey;
  bool ask = false;
};

class MarkerChoice : public QObject {
  Q_OBJECT
 public:
  explicit MarkerChoice(QWidget* window);

  // Opens `path`: emits ready() with the options to read it with (`options`
  // itself, or with the remembered markers) at once, or after the survey
  // (off the GUI thread) found nothing to ask; or opens the chooser, whose
  // Load emits chosen(). A newer open cancels a survey still running.
  void open(const QString& path, const io::ReadOptions& options);
  // Opens the chooser on `path` (window-modal, not blocking) once surveyed.
  void ask(const QString& path, const io::ReadOptions& options);
  // Markers…: the chooser on the data set shown (nothing without one).
  void ask(const std::shared_ptr<const Dataset>& data);
  // Whether a survey runs; cancel() stops it (no chooser, no ready()).
  bool surveying() const { return job_.busy(); }
  void cancel();
  // Whether `path` is a marker file: a regular file by its first bytes
  // (io::sniff), anything else by its name (.c3d, .trc).
  static bool is_marker_file(const QString& path);
  // Forgets every remembered choice (tests).
  static void forget_all();

 signals:
  void ready(const QString& path, const rotavg::io::ReadOptions& options);
  void chosen(const QString& path, const rotavg::io::ReadOptions& options);
  void status_changed(const QString& text);  // a survey started or was cancelled
  void surveyed(const QString& path);        // a survey's outcome arrived (before the chooser)

 private:
  void survey(const QString& path, const io::ReadOptions& options, bool force);
  void open_chooser(const QString& path, const io::ReadOptions& options,
                    const MarkerTrajectories& data, const MarkerSurvey& survey);

  struct Pending {
    QString path;
    io::ReadOptions options;
    bool force = false;  // ask whatever the survey finds (Markers…)
  };
  QWidget* window_;
  Pending pending_;  // the latest survey's file: the only outcome not dropped
  Job<MarkerSurveyed> job_;
};

}  // namespace rotavg::widgets
