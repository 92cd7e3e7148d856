// A LoadJob's progress bar and Cancel button, for the status bar: shown while
// the job runs, Cancel greyed once pressed.
#pragma once

#include <QWidget>

class QProgressBar;
class QPushButton;

namespace rotavg::widgets {

class LoadJob;

class LoadProgress : public QWidget {
  Q_OBJECT
 public:
  LoadProgress(LoadJob* job, QWidget* parent = nullptr);

 private:
  QProgressBar* bar_ = nullptr;
  QPushButton* cancel_ = nullptr;
};

}  // namespace rotavg::widgets
