#include "rotavg/widgets/marker_preview.hpp"

#include <QMouseEvent>
#include <QPainter>
#include <algorithm>
#include <cmath>

namespace rotavg::widgets {

MarkerPreview::MarkerPreview(QWidget* parent) : QWidget(parent) {
  setObjectName("marker_preview");
  setMinimumSize(240, 240);
  setToolTip(tr("The first frame's markers; drag to turn. Red: chosen, blue: relative to."));
}

void MarkerPreview::set_points(std::vector<Vec3> points, std::vector<bool> seen) {
  points_ = std::move(points);
  seen_ = std::move(seen);
  update();
}

void MarkerPreview::set_chosen(std::vector<bool> chosen) {
  chosen_ = std::move(chosen);
  update();
}

void MarkerPreview::set_parent_cluster(std::vector<bool> parent) {
  parent_ = std::move(parent);
  update();
}

void MarkerPreview::mousePressEvent(QMouseEvent* e) { last_ = e->pos(); }

void MarkerPreview::mouseMoveEvent(QMouseEvent* e) {
  const QPoint d = e->pos() - last_;
  last_ = e->pos();
  yaw_ += d.x() * 0.01;
  pitch_ = std::clamp(pitch_ + d.y() * 0.01, -3.2, 3.2);
  update();
}

void MarkerPreview::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), QColor(250, 250, 250));
  p.setRenderHint(QPainter::Antialiasing);
  // Orthographic: turn about z (yaw), then about x (pitch); draw x right, y up.
  const double cy = std::cos(yaw_), sy = std::sin(yaw_), cp = std::cos(pitch_),
               sp = std::sin(pitch_);
  std::vector<QPointF> xy(points_.size());
  Vec3 centre = Vec3::Zero();
  std::size_t n = 0;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (!seen_[i]) continue;
    centre += points_[i];
    ++n;
  }
  if (n == 0) return;
  centre /= double(n);
  double extent = 1e-9;
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (!seen_[i]) continue;
    const Vec3 v = points_[i] - centre;
    const double x = cy * v.x() - sy * v.y(), y0 = sy * v.x() + cy * v.y();
    xy[i] = QPointF(x, cp * y0 - sp * v.z());  // the second coordinate: screen up
    extent = std::max({extent, std::abs(xy[i].x()), std::abs(xy[i].y())});
  }
  const double scale = 0.45 * std::min(width(), height()) / extent;
  const QPointF mid(width() / 2.0, height() / 2.0);
  auto draw = [&](auto&& pick, const QColor& c, double r) {
    p.setPen(Qt::NoPen);
    p.setBrush(c);
    for (std::size_t i = 0; i < points_.size(); ++i) {
      if (!seen_[i] || !pick(i)) continue;
      p.drawEllipse(mid + QPointF(xy[i].x(), -xy[i].y()) * scale, r, r);
    }
  };
  auto in = [](const std::vector<bool>& v, std::size_t i) { return i < v.size() && v[i]; };
  draw([&](std::size_t i) { return !in(chosen_, i) && !in(parent_, i); }, QColor(150, 150, 150),
       2.5);
  draw([&](std::size_t i) { return in(parent_, i); }, QColor(31, 119, 180), 4.5);
  draw([&](std::size_t i) { return in(chosen_, i); }, QColor(214, 39, 40), 4.5);
}

}  // namespace rotavg::widgets
