// The marker chooser's preview: one frame's markers as dots in an orthographic
// projection that a mouse drag turns, the chosen ones highlighted.
#pragma once

#include <QPoint>
#include <QWidget>
#include <vector>

#include "rotavg/core/rotation.hpp"

namespace rotavg::widgets {

class MarkerPreview : public QWidget {
  Q_OBJECT
 public:
  explicit MarkerPreview(QWidget* parent = nullptr);
  // One position per marker (mm); `seen[i]` false: no position to draw.
  void set_points(std::vector<Vec3> points, std::vector<bool> seen);
  void set_chosen(std::vector<bool> chosen);          // highlighted (red) markers
  void set_parent_cluster(std::vector<bool> parent);  // the "relative to" markers (blue)
  QSize sizeHint() const override { return {320, 320}; }

 protected:
  void paintEvent(QPaintEvent*) override;
  void mousePressEvent(QMouseEvent* e) override;
  void mouseMoveEvent(QMouseEvent* e) override;

 private:
  std::vector<Vec3> points_;
  std::vector<bool> seen_, chosen_, parent_;
  double yaw_ = 0.6, pitch_ = -1.2;  // radians: the view turns about z, then tilts
  QPoint last_;
};

}  // namespace rotavg::widgets
