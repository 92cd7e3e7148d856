// Display options of the view: point size, colour by (angle, residual to a
// method, index, none), the pi ball, axes, grid, legend, results text and the
// length of the method axis lines.
#pragma once

#include <QWidget>

#include "rotavg/render/scene.hpp"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QSettings;

namespace rotavg::widgets {

class DisplayPanel : public QWidget {
  Q_OBJECT
 public:
  explicit DisplayPanel(QWidget* parent = nullptr);

  // Fills everything but SceneOptions::methods and title.
  void apply_to(render::SceneOptions& options) const;
  void set_from(const render::SceneOptions& options);
  // Ticks or clears the pi ball as the program's choice (emits changed, not ball_chosen).
  void set_ball(bool on);
  // The options under "display/..." (point_size, color_by, residual_method,
  // ball, axes, grid, legend, results_text, axis_length).
  void save_settings(QSettings& settings) const;
  void restore_settings(const QSettings& settings);

 signals:
  void changed();
  // The user clicked the pi ball: from now on the ball is theirs to set.
  void ball_chosen();

 private:
  QDoubleSpinBox* point_size_;
  QComboBox* color_by_;
  QComboBox* residual_method_;
  QCheckBox *ball_, *axes_, *grid_, *legend_, *results_text_;
  QDoubleSpinBox* axis_length_;
  bool updating_ = false;
};

}  // namespace rotavg::widgets
