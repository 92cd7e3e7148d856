// The window's four panels (Methods, Data, Plot, Display) as docks, and the
// layout a new user gets: Methods and Data side by side under the view, Plot
// a tab beside Data (shown), and Display at the right of the view on a wide
// window; all four as tabs under the view on a narrow one (below 1100 px),
// so the view keeps the window's width. View >
// Reset Layout returns to it, and a restored layout whose view would be
// squeezed (a layout saved on a bigger screen, say) is replaced by it.
// Resizing the window across kNarrow switches between the two forms; each
// form is kept as the user left it (docks moved, tabs raised) and comes back
// so when the window crosses back.
#pragma once

#include <QByteArray>
#include <QObject>

class QAction;
class QTimer;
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
  // The docks as they are (a restored state) are the layout of the window's
  // current form: a later resize across kNarrow keeps them for coming back.
  void adopt_current();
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

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  void follow_size();  // after a resize has rested: the form of the new width
  QMainWindow* window_;
  QDockWidget *methods_, *data_, *plot_, *display_;
  QAction* reset_;
  QTimer* resized_;
  bool narrow_ = false;                   // the form in place
  QByteArray wide_state_, narrow_state_;  // each form as the user left it
};

}  // namespace rotavg::widgets
