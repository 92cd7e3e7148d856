// The marker chooser (issue 25): which markers of a capture are the rigid
// segment fitted. The labels with a filter and their gap fractions, the rigid
// clusters found in the data (survey_markers; picking one checks its labels),
// an optional "relative to" cluster and a preview of the first frame.
#pragma once

#include <QDialog>

#include "rotavg/core/io/read_rotations.hpp"
#include "rotavg/core/markers_survey.hpp"

class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;

namespace rotavg::widgets {

class MarkerPreview;

class MarkerChooser : public QDialog {
  Q_OBJECT
 public:
  MarkerChooser(const QString& path, const MarkerTrajectories& data, const MarkerSurvey& survey,
                const io::ReadOptions& options, QWidget* parent = nullptr);

  // `options` with markers (and relative_to) as chosen.
  io::ReadOptions options() const;
  // Checks exactly the markers of found cluster `k` (and shows it as picked).
  void pick_cluster(int k);

 private:
  void check_labels(const std::vector<std::string>& labels);
  void apply_filter(const QString& text);
  void update_choice();
  std::vector<bool> mask_of(const std::vector<std::string>& labels) const;

  io::ReadOptions base_;
  MarkerSurvey survey_;
  std::vector<std::string> labels_;
  QLineEdit* filter_;
  QListWidget* list_;
  QListWidget* clusters_;
  QComboBox* relative_;
  MarkerPreview* preview_;
  QLabel* verdict_;
  QPushButton* load_ = nullptr;
};

}  // namespace rotavg::widgets
