// Display options of the view, one control per entry of
// render::display_options() (point size, colour by, residual method, the pi
// ball, axes, grid, legend, results text, axis lines): a check box for a
// flag, a spin box for a number, a combo box for a choice. The settings
// ("display/<key>") are written and read through the same table.
#pragma once

#include <QWidget>
#include <string_view>
#include <vector>

#include "rotavg/render/scene.hpp"

class QSettings;

namespace rotavg::widgets {

class DisplayPanel : public QWidget {
  Q_OBJECT
 public:
  explicit DisplayPanel(QWidget* parent = nullptr);

  // Fills every display option: everything but SceneOptions::methods and title.
  void apply_to(render::SceneOptions& options) const;
  void set_from(const render::SceneOptions& options);
  // Ticks or clears the pi ball as the program's choice (emits changed, not ball_chosen).
  void set_ball(bool on);

  // "display/<key>" of every option. Restoring keeps what is shown for a key
  // that is missing or holds a bad value, and emits nothing.
  void save_settings(QSettings& settings) const;
  void restore_settings(const QSettings& settings);

  // The control of display option `key` (its object name is the key), or null.
  QWidget* control(std::string_view key) const;

 signals:
  void changed();
  // The user clicked the pi ball: from now on the ball is theirs to set.
  void ball_chosen();

 private:
  std::string text_of(std::size_t option) const;
  void show_text(std::size_t option, const std::string& text);
  void update_enabled();

  std::vector<QWidget*> controls_;  // one per display option, in the table's order
  bool updating_ = false;
};

}  // namespace rotavg::widgets
