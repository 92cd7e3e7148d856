// The window's QSettings: its geometry and dock layout, the display panel's
// settings, whether the ball follows the data, the methods drawn.
#include <QSettings>
#include <QStringList>

#include "rotavg/widgets/display_panel.hpp"
#include "rotavg/widgets/dock_layout.hpp"
#include "rotavg/widgets/main_window.hpp"
#include "rotavg/widgets/methods_panel.hpp"

namespace rotavg::widgets {

void MainWindow::load_settings() {
  QSettings s;
  restoreGeometry(s.value("window/geometry").toByteArray());
  // A saved layout that would squeeze the view (saved on a bigger screen, or
  // docks dragged too far) is never worse than the default: it is replaced.
  if (!restoreState(s.value("window/state").toByteArray()) || docks_->squeezed())
    docks_->apply_default();
  else
    docks_->adopt_current();
  display_->restore_settings(s);
  ball_auto_ = s.value("display/ball_auto", true).toBool();
  if (s.contains("methods/shown")) {
    std::vector<std::string> ids;
    for (const QString& id : s.value("methods/shown").toStringList())
      ids.push_back(id.toStdString());
    methods_->set_shown(ids);
  }
}

void MainWindow::save_settings() const {
  QSettings s;
  s.setValue("window/geometry", saveGeometry());
  s.setValue("window/state", saveState());
  display_->save_settings(s);
  s.setValue("display/ball_auto", ball_auto_);
  QStringList shown;
  for (const auto& id : methods_->shown()) shown << QString::fromStdString(id);
  s.setValue("methods/shown", shown);
}

}  // namespace rotavg::widgets
