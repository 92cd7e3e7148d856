#include "scene_part.hpp"

#include <vtkCamera.h>
#include <vtkCoordinate.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkWindow.h>

#include <algorithm>
#include <cmath>

#include "rotavg/core/angles.hpp"

namespace rotavg::render::detail {

ScreenBox text_box(vtkTextActor* t, vtkRenderer* renderer) {
  double b[4];  // xmin, xmax, ymin, ymax, from the actor's anchor
  t->GetBoundingBox(renderer, b);
  const int* at = t->GetPositionCoordinate()->GetComputedDisplayValue(renderer);
  return {at[0] + b[0], at[1] + b[2], at[0] + b[1], at[1] + b[3]};
}

double world_per_pixel(vtkRenderer* renderer, const FrameMetrics& metrics, const Vec3& at) {
  vtkCamera* cam = renderer->GetActiveCamera();
  const double height = std::max(1, metrics.height);
  if (cam->GetParallelProjection()) return 2 * cam->GetParallelScale() / height;
  Vec3 position, focal;
  cam->GetPosition(position.data());
  cam->GetFocalPoint(focal.data());
  const double depth = std::max(0.0, (at - position).dot((focal - position).normalized()));
  return 2 * depth * std::tan(0.5 * cam->GetViewAngle() * kPi / 180) / height;
}

int FrameMetrics::font_px(double fraction) const {
  return std::max(int(std::lround(9 * text_ratio)), int(std::lround(fraction * unit)));
}

int FrameMetrics::font_size(double px) const {
  return std::max(1, int(std::lround(px / text_ratio)));
}

FrameMetrics FrameMetrics::of_size(int width, int height) {
  FrameMetrics m;
  m.width = width;
  m.height = height;
  m.unit = std::max(1.0, std::min(width / (4.0 / 3.0), double(height)));
  m.line_px = std::max(2.0, std::round(m.unit / 400));
  // A 4000-pixel figure looks like the screen, only finer.
  m.point_scale = std::max(1.0, m.unit / 900);
  return m;
}

FrameMetrics FrameMetrics::of(vtkRenderer* renderer) {
  const int* size = renderer->GetSize();
  FrameMetrics m = of_size(size[0], size[1]);
  if (vtkWindow* w = renderer->GetVTKWindow(); w && w->GetDPI() > 0)
    m.text_ratio = w->GetDPI() / 72.0;
  return m;
}

}  // namespace rotavg::render::detail
