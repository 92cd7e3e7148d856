// The window's four panels (Methods, Data, Plot, Display) as docks, and the
// layout a new user gets: Methods and Data side by side under the view, Plot
// a tab beside Data (shown), and Display at the right of the view on a wide
// window; all four as tabs under the view on a narrow one (below 1100 px),
// so the view keeps the window's width. View >
// Reset Layout returns to it, and a restored layout whose view would be
// squeezed (a layout saved on a bigger screen, say) is replaced by it.
#pragma once

#include <QObject>

class QAction;
class QDockWidget;
class QMainWindow;
class QWidget;

namespace rotavg::widgets {

class DockLayout : public QObject {
  Q_OBJECT
 public:
  // Wraps the panels into docks of `window` (object names methods_dock,
  // data_dock, plot_dock, display_dock, which saveState() keys on).
  DockLayout(QMainWindow* window, QWidget* methods, QWidget* data, QWidget* plot, QWidget* display);

  // The default layout for the window's current size.
  void apply_default();
  // True when the central view gets less than half the width or a third of
  // the height of the window, or a visible dock less than its minimum.
  bool squeezed() const;
  // View > Reset Layout.
  QAction* reset_action() const { return reset_; }
  QDockWidget* methods() const { return methods_; }
  QDockWidget* data() const { return data_; }
  QDockWidget* plot() const { return plot_; }
  QDockWidget* display() const { return display_; }

  static constexpr int kNarrow = 1100;  // px: below this, the docks are tabs

 private:
  QMainWindow* window_;
  QDockWidget *methods_, *data_, *plot_, *display_;
  QAction* reset_;
};

}  // namespace rotavg::widgets
