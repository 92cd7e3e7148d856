#include "rotavg/widgets/box_select.hpp"

#include <vtkCamera.h>
#include <vtkMatrix4x4.h>
#include <vtkRenderer.h>

#include <QKeyEvent>
#include <QMouseEvent>
#include <QRubberBand>

#include "rotavg/core/rotation.hpp"
#include "rotavg/widgets/scene_view.hpp"

namespace rotavg::widgets {

std::vector<std::size_t> samples_in_box(SceneView& view, const RotationSet& set, const QRect& box) {
  vtkRenderer* ren = view.scene().renderer();
  const int* size = ren->GetSize();
  const int* origin = ren->GetOrigin();
  if (size[0] <= 0 || size[1] <= 0) return {};
  // World to normalised device coordinates, then to the renderer's pixels.
  vtkMatrix4x4* m = ren->GetActiveCamera()->GetCompositeProjectionTransformMatrix(
      ren->GetTiledAspectRatio(), -1, 1);
  double a[4][4];
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) a[r][c] = m->GetElement(r, c);
  std::vector<std::size_t> inside;
  for (std::size_t i = 0; i < set.size(); ++i) {
    const Vec3 p = rotvec_from_quat(set.rotations[i]);
    double clip[4];
    for (int r = 0; r < 4; ++r)
      clip[r] = a[r][0] * p.x() + a[r][1] * p.y() + a[r][2] * p.z() + a[r][3];
    if (clip[3] <= 0) continue;  // behind the camera
    const double x = origin[0] + (clip[0] / clip[3] + 1) / 2 * size[0];
    const double y = origin[1] + (clip[1] / clip[3] + 1) / 2 * size[1];
    if (x >= box.left() && x <= box.right() + 1 && y >= box.top() && y <= box.bottom() + 1)
      inside.push_back(i);
  }
  return inside;
}

BoxSelect::BoxSelect(SceneView* view)
    : QObject(view), view_(view), band_(new QRubberBand(QRubberBand::Rectangle, view)) {
  setObjectName("box_select");
  view_->installEventFilter(this);
}

void BoxSelect::select(const QRect& box) {
  // Widget corners to display coordinates (device pixels, y up).
  const QPoint a = view_->to_display(box.topLeft()), b = view_->to_display(box.bottomRight());
  const QRect display = QRect(a, b).normalized();
  emit picked(samples_in_box(*view_, view_->set(), display));
}

bool BoxSelect::eventFilter(QObject* watched, QEvent* event) {
  if (watched != view_) return false;
  const auto box_mods = Qt::ShiftModifier | Qt::ControlModifier;
  switch (event->type()) {
    case QEvent::MouseButtonPress: {
      auto* e = static_cast<QMouseEvent*>(event);
      if (e->button() != Qt::LeftButton || (e->modifiers() & box_mods) != box_mods) return false;
      active_ = true;
      origin_ = e->position().toPoint();
      band_->setGeometry(QRect(origin_, QSize()));
      band_->show();
      return true;
    }
    case QEvent::MouseMove: {
      if (!active_) return false;
      auto* e = static_cast<QMouseEvent*>(event);
      band_->setGeometry(QRect(origin_, e->position().toPoint()).normalized());
      return true;
    }
    case QEvent::MouseButtonRelease: {
      if (!active_) return false;
      active_ = false;
      band_->hide();
      auto* e = static_cast<QMouseEvent*>(event);
      select(QRect(origin_, e->position().toPoint()).normalized());
      return true;
    }
    case QEvent::KeyPress:
      if (static_cast<QKeyEvent*>(event)->key() == Qt::Key_Escape) emit picked({});
      return false;  // Escape also clears the click selection (SelectionSync)
    default:
      return false;
  }
}

}  // namespace rotavg::widgets
