#include "outlier_crosses.hpp"

#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkPoints.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>

#include "scene_data.hpp"

namespace rotavg::render::detail {

OutlierCrosses::OutlierCrosses(std::shared_ptr<const std::vector<Vec3>> phi,
                               std::vector<std::size_t> flagged, double point_size,
                               std::size_t moving_step)
    : phi_(std::move(phi)),
      flagged_(std::move(flagged)),
      point_size_(point_size),
      moving_step_(std::max<std::size_t>(1, moving_step)) {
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
  // Four arms from just past the point's rim (its radius and a stroke) out by
  // the point's size again, at least 4 px; strokes a quarter of the point.
  const double point_px = point_size_ * metrics.point_scale;
  line_px_ = std::clamp(0.25 * point_px, 1.0, 0.75 * std::max(1.5, metrics.line_px));
  const double inner_px = 0.5 * point_px + line_px_, outer_px = inner_px + std::max(4.0, point_px);
  const std::size_t step =
      moving_ && flagged_.size() > kAlwaysCrossed
          ? std::min(moving_step_, std::max<std::size_t>(1, flagged_.size() / kAlwaysCrossed))
          : 1;
  segments_.clear();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  for (std::size_t k = 0; k < flagged_.size(); k += step) {
    // A cross lies a cross's size behind its point, in the cloud's depth: the
    // points in front of it, its own too, are drawn over it.
    const double px = world_per_pixel(renderer, metrics, (*phi_)[flagged_[k]]) / std::sqrt(2.0);
    const Vec3 p = (*phi_)[flagged_[k]] + 2 * outer_px * px * forward;
    for (const Vec3& d :
         {Vec3(right + up), Vec3(right - up), Vec3(-right + up), Vec3(-right - up)}) {
      const Vec3 a0 = p + inner_px * px * d, a1 = p + outer_px * px * d;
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
