#include "outlier_crosses.hpp"

#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>

namespace rotavg::render::detail {

OutlierCrosses::OutlierCrosses(std::shared_ptr<const std::vector<Vec3>> phi,
                               std::vector<std::size_t> flagged, double point_size)
    : phi_(std::move(phi)), flagged_(std::move(flagged)), point_size_(point_size) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data_);
  actor_->SetMapper(mapper);
  const Rgb c = outlier_color();
  actor_->GetProperty()->SetColor(c.r, c.g, c.b);
  actor_->GetProperty()->LightingOff();
  actor_->PickableOff();
}

std::vector<vtkProp*> OutlierCrosses::props() const { return {actor_.Get()}; }

void OutlierCrosses::layout(vtkRenderer* renderer, const FrameMetrics& metrics) {
  vtkCamera* cam = renderer->GetActiveCamera();
  Vec3 position, focal, up;  // the crosses lie in the view plane
  cam->GetPosition(position.data());
  cam->GetFocalPoint(focal.data());
  cam->GetViewUp(up.data());
  const Vec3 forward = (focal - position).normalized();
  const Vec3 right = forward.cross(up).normalized();
  up = right.cross(forward);
  // Arms reach past the point's rim (half-diagonal in pixels).
  const double arm_px = std::max(5.0, 1.1 * point_size_ * metrics.point_scale);
  line_px_ = std::max(1.5, 0.75 * metrics.line_px);
  segments_.clear();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  for (const std::size_t i : flagged_) {
    const Vec3& p = (*phi_)[i];
    const double a = arm_px * world_per_pixel(renderer, metrics, p) / std::sqrt(2.0);
    for (const Vec3& d : {Vec3(a * (right + up)), Vec3(a * (right - up))}) {
      const Vec3 a0 = p - d, a1 = p + d;
      segments_.emplace_back(a0, a1);
      const vtkIdType ids[2] = {points->InsertNextPoint(a0.data()),
                                points->InsertNextPoint(a1.data())};
      lines->InsertNextCell(2, ids);
    }
  }
  data_->SetPoints(points);
  data_->SetLines(lines);
  actor_->GetProperty()->SetLineWidth(float(line_px_));
}

void OutlierCrosses::set_raster_visible(bool on) { actor_->SetVisibility(on); }

void OutlierCrosses::add_vector_geometry(VectorGeometry& out) const {
  for (const auto& [a, b] : segments_)
    out.lines.push_back({a, b, outlier_color(), line_px_, false});
}

}  // namespace rotavg::render::detail
