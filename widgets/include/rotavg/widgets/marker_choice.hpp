// When the window opens a marker file (C3D, TRC) without --markers, and the
// file holds more than one candidate cluster (or one, and a fit of all its
// markers that the rigidity check refuses), the marker chooser asks which segment to fit; the
// answer is remembered per file (QSettings "marker_choice/..."), as the recent files remember a
// format.
#pragma once

#include <QObject>
#include <QString>
#include <memory>
#include <optional>

#include "rotavg/core/io/read_rotations.hpp"
#include "rotavg/core/markers_survey.hpp"
#include "rotavg/widgets/dataset.hpp"

class QWidget;

namespace rotavg::widgets {

class MarkerChoice : public QObject {
  Q_OBJECT
 public:
  explicit MarkerChoice(QWidget* window);

  // The options to read `path` with now: `options` itself, or with the
  // remembered markers; nothing when the chooser was opened instead (its
  // Load emits chosen()).
  std::optional<io::ReadOptions> resolve(const QString& path, const io::ReadOptions& options);
  // Opens the chooser on `path` (window-modal, not blocking).
  void ask(const QString& path, const io::ReadOptions& options);
  // Markers…: the chooser on the data set shown (nothing without one).
  void ask(const std::shared_ptr<const Dataset>& data);
  // Forgets every remembered choice (tests).
  static void forget_all();

 signals:
  void chosen(const QString& path, const rotavg::io::ReadOptions& options);

 private:
  void open_chooser(const QString& path, const io::ReadOptions& options,
                    const MarkerTrajectories& data, const MarkerSurvey& survey);

  QWidget* window_;
};

}  // namespace rotavg::widgets
