#include "scene_camera.hpp"

#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "views.hpp"

namespace rotavg::render::detail {

void place_camera(vtkRenderer* renderer, SceneData& data, const TextLines* results_text,
                  const FrameMetrics& metrics) {
  // Shift the 3-D figure left and up, clear of the legend and the note, and
  // up again over the results text at the bottom.
  const SceneOptions& options = data.options;
  const bool keys = options.show_legend;  // at the right
  const bool top_text = options.show_note || !options.title.empty();
  const double results_height =  // fraction of the window
      results_text && metrics.height > 0 ? results_text->height(metrics) + 0.02 : 0.0;
  renderer->GetActiveCamera()->SetWindowCenter(keys ? 0.14 : 0.0,
                                               (top_text ? -0.1 : 0.0) - results_height);
  if (data.pending_view) {
    fit_camera(renderer, data, *data.pending_view);
    if (results_height > 0) renderer->GetActiveCamera()->Zoom(1.0 - results_height);
    data.pending_view.reset();
  }
}

void fit_camera(vtkRenderer* renderer, const SceneData& data, const std::string& view) {
  const ViewDirection d = view_direction(view);
  auto* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(d.towards_camera.data());
  camera->SetViewUp(d.up.data());
  camera->SetViewAngle(30);
  // An axis view is a projection onto a coordinate plane, read like a 2-D
  // plot: parallel, so the box's front and back faces (and the ball) coincide.
  camera->SetParallelProjection(view != "iso");
  auto b = data.fit_bounds();
  renderer->ResetCamera(b.data());
  if (camera->GetParallelProjection()) {
    // The plane's own extent, not a sphere: the box's square, the method
    // lines' projections and the cloud.
    const Vec3 up = d.up.normalized(), right = d.towards_camera.cross(d.up).normalized();
    const double h = data.axes_half();
    double half_h = std::max(h, data.radius), half_w = half_h;
    const double length = data.line_half_length();
    for (const auto& id : data.options.methods)
      if (const auto* m = data.result(id)) {
        const Vec3 phi = m->axis_only ? *m->axis_only : rotvec_from_quat(m->rotation);
        if (phi.norm() < 1e-12) continue;
        const Vec3 end = length * phi.normalized();
        half_h = std::max(half_h, std::abs(end.dot(up)));
        half_w = std::max(half_w, std::abs(end.dot(right)));
      }
    const int* size = renderer->GetSize();
    const double aspect = size[1] > 0 ? double(size[0]) / size[1] : 1.0;
    // Room for the tick labels, and for the title and note above the origin
    // (the figure's centre sits a tenth of the height above the window's).
    camera->SetParallelScale(std::max(half_h, half_w / aspect) / 0.63);
  } else {
    camera->Zoom(0.85);  // room for the tick labels and titles outside the box
  }
}

void set_camera(vtkCamera* camera, const Vec3& position, const Vec3& focal, const Vec3& up) {
  if (!position.allFinite() || !focal.allFinite() || !up.allFinite())
    throw std::invalid_argument("camera: coordinates must be finite");
  const double limit = max_camera_coordinate;
  if (position.cwiseAbs().maxCoeff() > limit || focal.cwiseAbs().maxCoeff() > limit)
    throw std::invalid_argument(
        "camera: position and focal point must lie within 1e6 of the origin on each axis "
        "(the figure spans a few units)");
  const Vec3 dir = focal - position;
  if (dir.norm() < 1e-12) throw std::invalid_argument("camera: position equals focal point");
  // The up vector's length does not matter: scale it before normalising, so
  // tiny or huge components neither vanish nor overflow.
  const double up_scale = up.cwiseAbs().maxCoeff();
  if (up_scale == 0) throw std::invalid_argument("camera: up vector is zero");
  if (dir.normalized().cross((up / up_scale).normalized()).norm() < 1e-6)
    throw std::invalid_argument("camera: up vector is parallel to the view direction");
  camera->SetPosition(position.data());
  camera->SetFocalPoint(focal.data());
  camera->SetViewUp(up.data());
  camera->OrthogonalizeViewUp();
  camera->ParallelProjectionOff();
}

}  // namespace rotavg::render::detail
