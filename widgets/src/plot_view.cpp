#include "rotavg/widgets/plot_view.hpp"

#include <vtkGenericOpenGLRenderWindow.h>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>
#include <cmath>

namespace rotavg::widgets {
namespace {
// A press and release closer than this (device pixels) is a click, not a brush.
constexpr int kClickSlop = 4;
// Of the 800 x 500 figure's fonts and margins: 12 px tick labels, as the
// window's own text.
constexpr double kScale = 0.9;
}  // namespace

PlotView::PlotView(QWidget* parent) : VtkView(parent) {
  setObjectName("plot_view");
  setMinimumSize(200, 120);
  setToolTip(tr("Click: select the nearest sample. Drag: average only the samples of the subset "
                "in that range. Shift-drag: add the range to the subset. Escape: clear the "
                "band."));
  // Fonts and margins are sized in device pixels by the layout's scale.
  set_text_follows_ratio(false);
  plot_.attach(render_window());
}

QSize PlotView::device_pixels() const {
  const QSize s = size() * devicePixelRatioF();  // as QOpenGLWidget rounds its framebuffer
  return {std::max(1, s.width()), std::max(1, s.height())};
}

void PlotView::set_series(std::optional<render::PlotSeries> series) {
  brush_.reset();
  plot_.set_brush(std::nullopt);  // the band goes with the brush
  if (!series) {
    plot_.clear();
    request_render();
    return;
  }
  const QSize d = device_pixels();
  try {
    plot_.set_series(std::move(*series), d.width(), d.height(), kScale * devicePixelRatioF());
  } catch (...) {
    request_render();
    throw;
  }
  request_render();
}

void PlotView::set_marker(std::optional<std::size_t> sample) {
  plot_.set_marker(sample);
  request_render();
}

void PlotView::set_band(std::optional<std::pair<double, double>> range) {
  plot_.set_brush(range);
  request_render();
}

void PlotView::set_selected(std::vector<std::uint8_t> selected) {
  if (!plot_.has_series() || plot_.series().selected == selected) return;
  render::PlotSeries s = plot_.series();
  if (!selected.empty() && selected.size() != s.x.size()) return;  // not this series' samples
  s.selected = std::move(selected);
  const QSize d = device_pixels();
  plot_.set_series(std::move(s), d.width(), d.height(), kScale * devicePixelRatioF());
  request_render();
}

void PlotView::drop_brush() {
  brush_.reset();
  set_band(std::nullopt);
}

void PlotView::clear_brush() {
  const bool had = brush_.has_value();
  brush_.reset();
  set_band(std::nullopt);
  if (had) emit brush_cleared();
}

std::optional<QPointF> PlotView::sample_position(std::size_t index) const {
  const render::PlotSeries& s = plot_.series();
  if (!plot_.has_series() || index >= s.x.size()) return std::nullopt;
  // Display x from the axis; y by the same mapping on the left axis,
  // through nearest_sample's inverse: the plot area's rectangle.
  const double dpr = devicePixelRatioF();
  const double dx = plot_.display_x(s.x[index]);
  const double dy = plot_.display_y(s.y[index]);
  return QPointF(dx / dpr, (device_pixels().height() - 1 - dy) / dpr);
}

double PlotView::position_of_x(double x) const { return plot_.display_x(x) / devicePixelRatioF(); }

void PlotView::resizeGL(int w, int h) {
  VtkView::resizeGL(w, h);
  stale_layout_ = true;  // laid out once, before the next frame
}

void PlotView::paintGL() {
  if (stale_layout_) {
    stale_layout_ = false;
    const QSize d = device_pixels();
    plot_.resize(d.width(), d.height(), kScale * devicePixelRatioF());
  }
  VtkView::paintGL();
}

void PlotView::mousePressEvent(QMouseEvent* e) {
  setFocus();
  const QPoint p = to_display(e->position());
  press_.reset();
  dragging_ = false;
  if (e->button() == Qt::LeftButton && plot_.has_series() && plot_.in_plot_area(p.x(), p.y()))
    press_ = p;
  e->accept();
}

void PlotView::mouseMoveEvent(QMouseEvent* e) {
  e->accept();
  if (!press_) return;
  const QPoint p = to_display(e->position());
  if (!dragging_ && std::abs(p.x() - press_->x()) <= kClickSlop) return;
  dragging_ = true;
  set_band(std::make_pair(plot_.data_x(press_->x()), plot_.data_x(p.x())));
}

void PlotView::mouseReleaseEvent(QMouseEvent* e) {
  e->accept();
  if (!press_ || e->button() != Qt::LeftButton) return;
  const QPoint p = to_display(e->position()), at = *press_;
  press_.reset();
  if (!dragging_) {
    if (const auto hit = plot_.nearest_sample(p.x(), p.y())) emit sample_clicked(*hit);
    return;
  }
  dragging_ = false;
  const double a = plot_.data_x(at.x()), b = plot_.data_x(p.x());
  brush_ = std::make_pair(std::min(a, b), std::max(a, b));
  set_band(brush_);
  emit range_brushed(brush_->first, brush_->second, e->modifiers().testFlag(Qt::ShiftModifier));
}

void PlotView::wheelEvent(QWheelEvent* e) { e->ignore(); }  // the panel scrolls, not the chart

void PlotView::keyPressEvent(QKeyEvent* e) {
  if (e->key() == Qt::Key_Escape && brush_) {
    clear_brush();
    e->accept();
    return;
  }
  e->ignore();  // to the window (Escape then clears the selection there)
}

}  // namespace rotavg::widgets
