#include "rotavg/widgets/dock_layout.hpp"

#include <QAction>
#include <QDockWidget>
#include <QEvent>
#include <QLayout>
#include <QMainWindow>
#include <QTimer>
#include <algorithm>

namespace rotavg::widgets {
namespace {

QDockWidget* dock(QMainWindow* window, const QString& title, const char* name, QWidget* panel) {
  auto* d = new QDockWidget(title, window);
  d->setObjectName(name);
  d->setWidget(panel);
  return d;
}

}  // namespace

DockLayout::DockLayout(QMainWindow* window, QWidget* methods, QWidget* data, QWidget* plot,
                       QWidget* display)
    : QObject(window),
      window_(window),
      methods_(dock(window, tr("Methods"), "methods_dock", methods)),
      data_(dock(window, tr("Data"), "data_dock", data)),
      plot_(dock(window, tr("Plot"), "plot_dock", plot)),
      display_(dock(window, tr("Display"), "display_dock", display)),
      reset_(new QAction(tr("Reset &Layout"), this)) {
  reset_->setToolTip(tr("The panels where a new window has them, for its size"));
  connect(reset_, &QAction::triggered, this, &DockLayout::apply_default);
  // The bottom row runs under Display too: Data's columns get that width, and
  // Display, a short panel, is only as tall as the view.
  window_->setCorner(Qt::BottomRightCorner, Qt::BottomDockWidgetArea);
  window_->addDockWidget(Qt::BottomDockWidgetArea, methods_);
  window_->addDockWidget(Qt::BottomDockWidgetArea, data_);
  window_->addDockWidget(Qt::BottomDockWidgetArea, plot_);
  window_->addDockWidget(Qt::RightDockWidgetArea, display_);
  apply_default();
  // A live resize (a window manager's drag sends many): the form changes once
  // it rests.
  resized_ = new QTimer(this);
  resized_->setSingleShot(true);
  resized_->setInterval(120);
  connect(resized_, &QTimer::timeout, this, &DockLayout::follow_size);
  window_->installEventFilter(this);
}

bool DockLayout::eventFilter(QObject* watched, QEvent* event) {
  if (watched == window_ && event->type() == QEvent::Resize) resized_->start();
  return QObject::eventFilter(watched, event);
}

void DockLayout::adopt_current() {
  narrow_ = window_->width() < kNarrow;
  wide_state_.clear();
  narrow_state_.clear();
}

void DockLayout::follow_size() {
  const bool narrow = window_->width() < kNarrow;
  if (narrow == narrow_) return;
  (narrow_ ? narrow_state_ : wide_state_) = window_->saveState();
  const QByteArray& back = narrow ? narrow_state_ : wide_state_;
  if (back.isEmpty() || !window_->restoreState(back) || squeezed()) {
    apply_default();
    return;
  }
  narrow_ = narrow;
}

void DockLayout::apply_default() {
  const QSize size = window_->size();
  // Hidden while they move: a dock standing beside the others for a moment
  // (Plot beside the Methods and Data tabs, say) would widen the window for good.
  for (QDockWidget* d : {methods_, data_, plot_, display_}) {
    d->setFloating(false);
    d->hide();
  }
  window_->addDockWidget(Qt::BottomDockWidgetArea, methods_);
  // The methods panel as tall as its rows need, but never more than 45% of the
  // window: a short window keeps a usable view, and the table scrolls.
  const int wanted = methods_->widget()->sizeHint().height() + 30;  // and the tab or title bar
  const int bottom = std::clamp(wanted, std::min(220, size.height() * 45 / 100),
                                std::max(size.height() * 3 / 10, size.height() * 45 / 100));
  const bool narrow = size.width() < kNarrow;
  narrow_ = narrow;
  if (narrow) {
    window_->tabifyDockWidget(methods_, data_);
    window_->tabifyDockWidget(data_, plot_);
    window_->tabifyDockWidget(plot_, display_);
  } else {
    window_->splitDockWidget(methods_, data_, Qt::Horizontal);
    // The plot shares Data's place (a tab), so the view is not squeezed.
    window_->tabifyDockWidget(data_, plot_);
    window_->addDockWidget(Qt::RightDockWidgetArea, display_);
  }
  // The tab in front is the one shown last (and raised).
  QDockWidget* front = narrow ? methods_ : plot_;  // Plot: the first step of the pendulum study
  for (QDockWidget* d : {methods_, data_, plot_, display_})
    if (d != front) d->show();
  front->show();
  front->raise();
  // A window not shown yet has no tab bars: raised again once it has.
  QTimer::singleShot(0, front, [front] { front->raise(); });
  if (narrow) {
    window_->resizeDocks({methods_}, {bottom}, Qt::Vertical);
    return;
  }
  // Methods as wide as its nine columns need (about 640 px), Data the rest.
  const int side = 270, left = std::min(660, size.width() * 3 / 5);
  window_->resizeDocks({methods_, data_}, {left, size.width() - left}, Qt::Horizontal);
  window_->resizeDocks({methods_}, {bottom}, Qt::Vertical);
  window_->resizeDocks({display_}, {side}, Qt::Horizontal);
}

bool DockLayout::squeezed() const {
  if (window_->layout()) window_->layout()->activate();
  const QWidget* view = window_->centralWidget();
  if (!view) return false;
  if (view->width() < window_->width() / 2 || view->height() < window_->height() / 3) return true;
  for (const QDockWidget* d : {methods_, data_, plot_, display_}) {
    if (d->isFloating() || !d->isVisible()) continue;
    const QSize min = d->minimumSizeHint();
    if (d->width() < min.width() || d->height() < min.height()) return true;
  }
  return false;
}

}  // namespace rotavg::widgets
