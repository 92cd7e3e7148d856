// Box selection in the 3-D view: Shift+Ctrl-drag draws a rubber band and
// picks the samples whose points project inside it (the renderer's
// world-to-display transform, one pass over the samples), which the view
// then marks and Samples > Exclude Selected / Keep Only Selected take.
// Escape clears them. An event filter on the view: the camera's own mouse
// handling is untouched without the modifiers.
#pragma once

#include <QObject>
#include <QPoint>
#include <QRect>
#include <cstddef>
#include <vector>

#include "rotavg/core/rotation_set.hpp"

class QRubberBand;

namespace rotavg::widgets {

class SceneView;

// The samples of `set` whose rotation vectors the renderer of `view` shows
// inside `box` (VTK display coordinates, device pixels, origin bottom-left).
std::vector<std::size_t> samples_in_box(SceneView& view, const RotationSet& set, const QRect& box);

class BoxSelect : public QObject {
  Q_OBJECT
 public:
  explicit BoxSelect(SceneView* view);

  // Picks the samples inside `box` (widget coordinates), as a drag does.
  void select(const QRect& box);

 signals:
  // The samples picked by a box (empty: cleared).
  void picked(const std::vector<std::size_t>& rows);

 protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  SceneView* view_;
  QRubberBand* band_;
  QPoint origin_;
  bool active_ = false;
};

}  // namespace rotavg::widgets
