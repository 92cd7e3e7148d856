#include "rotavg/widgets/scene_view.hpp"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCoordinate.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <algorithm>

#include "rotavg/core/rotation.hpp"

namespace rotavg::widgets {

SceneView::SceneView(QWidget* parent) : VtkView(parent), scene_(std::make_shared<render::Scene>()) {
  scene_->add_to(render_window());

  // The selection marker: a big magenta dot (no method uses magenta) at the
  // selected point, a fixed size on screen whatever the zoom.
  marker_ = vtkPolyData::New();
  vtkNew<vtkPoints> pts;
  pts->InsertNextPoint(0, 0, 0);
  vtkNew<vtkCellArray> verts;
  const vtkIdType id = 0;
  verts->InsertNextCell(1, &id);
  marker_->SetPoints(pts);
  marker_->SetVerts(verts);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(marker_);
  highlight_ = vtkActor::New();
  highlight_->SetMapper(mapper);
  highlight_->GetProperty()->SetColor(0.85, 0.0, 0.85);
  highlight_->GetProperty()->SetRenderPointsAsSpheres(true);
  highlight_->PickableOff();
  highlight_->VisibilityOff();
  // On an overlay layer with the scene's camera, over the scene's two: the
  // scene clears its own renderers' props when it rebuilds, and the marker
  // must stay on top.
  overlay_ = vtkRenderer::New();
  overlay_->SetLayer(2);
  overlay_->InteractiveOff();
  overlay_->AddActor(highlight_);
  overlay_->SetActiveCamera(scene_->renderer()->GetActiveCamera());
  render_window()->SetNumberOfLayers(3);
  render_window()->AddRenderer(overlay_);

  connect(this, &VtkView::clicked, this, &SceneView::on_clicked);
  connect(this, &VtkView::moving_changed, this,
          [this](bool moving) { scene_->set_moving(moving); });
  connect(this, &VtkView::key_pressed, this, [this](int key) {
    if (key == Qt::Key_R) reset_camera();
  });
}

SceneView::~SceneView() {
  overlay_->Delete();
  highlight_->Delete();
  marker_->Delete();
}

void SceneView::swap_scene(std::shared_ptr<render::Scene> scene,
                           std::shared_ptr<const RotationSet> set) {
  // Releasing the old scene's GL resources needs our context.
  auto swap = [&] {
    scene_->remove_from(render_window());
    scene_ = std::move(scene);
  };
  if (!with_context(swap)) swap();
  scene_->add_to(render_window());
  overlay_->SetActiveCamera(scene_->renderer()->GetActiveCamera());
  set_ = std::move(set);
}

void SceneView::adopt_scene(std::shared_ptr<render::Scene> scene,
                            std::shared_ptr<const RotationSet> set) {
  held_.reset();
  swap_scene(std::move(scene), std::move(set));
  selected_.reset();
  marked_.clear();
  update_highlight();
  request_render();
}

void SceneView::show_points_first(std::shared_ptr<render::Scene> scene,
                                  std::shared_ptr<const RotationSet> set,
                                  const render::SceneOptions& options) {
  if (!held_) held_.reset(new Held{scene_, set_, selected_});
  swap_scene(std::move(scene), std::move(set));
  scene_->set_options(options);
  scene_->reset_camera();
  // Thinned, as while the camera moves: the whole cloud of 10^6 points would
  // hold the window for most of a second, and it comes with the averages.
  scene_->set_moving(true);
  selected_.reset();
  update_highlight();
  request_render();
}

void SceneView::drop_points_first() {
  if (!held_) return;
  const std::unique_ptr<Held> back = std::move(held_);
  swap_scene(back->scene, back->set);
  selected_ = back->selected;
  update_highlight();
  request_render();
}

void SceneView::set_options(const render::SceneOptions& options) {
  scene_->set_options(options);
  update_highlight();
  request_render();
}

void SceneView::reset_camera() {
  scene_->reset_camera();
  request_render();
}

void SceneView::apply_view(const std::string& name) {
  scene_->apply_view(name);
  request_render();
}

void SceneView::set_selected(std::optional<std::size_t> index) {
  if (held_) {  // a selection in the tables, which show the held data set
    held_->selected = index;
    return;
  }
  if (index && *index >= set_->size()) index.reset();
  selected_ = index;
  update_highlight();
  request_render();
}

void SceneView::set_marked(std::vector<std::size_t> rows) {
  rows.erase(
      std::remove_if(rows.begin(), rows.end(), [this](std::size_t i) { return i >= set_->size(); }),
      rows.end());
  marked_ = std::move(rows);
  update_highlight();
  request_render();
}

void SceneView::update_highlight() {
  std::vector<std::size_t> rows = marked_;
  if (selected_) rows.push_back(*selected_);
  if (rows.empty()) {
    highlight_->VisibilityOff();
    return;
  }
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> verts;
  for (const std::size_t i : rows) {
    if (i >= set_->size()) continue;  // marks of the data set held (show_points_first)
    const Vec3 p = rotvec_from_quat(set_->rotations[i]);
    const vtkIdType id = pts->InsertNextPoint(p.x(), p.y(), p.z());
    verts->InsertNextCell(1, &id);
  }
  marker_->SetPoints(pts);
  marker_->SetVerts(verts);
  marker_->Modified();
  const double size = std::max(11.0, 2.5 * scene_->options().point_size);
  highlight_->GetProperty()->SetPointSize(float(size * devicePixelRatioF()));
  highlight_->VisibilityOn();
}

std::optional<std::size_t> SceneView::pick(QPoint display) {
  std::optional<std::size_t> hit;
  // The picker may need the render window's current size and camera.
  if (!with_context([&] { hit = scene_->pick_sample(display.x(), display.y()); })) {
    hit = scene_->pick_sample(display.x(), display.y());
  }
  return hit;
}

std::optional<QPoint> SceneView::display_position(std::size_t index) {
  if (index >= set_->size()) return std::nullopt;
  const Vec3 p = rotvec_from_quat(set_->rotations[index]);
  vtkNew<vtkCoordinate> c;
  c->SetCoordinateSystemToWorld();
  c->SetValue(p.x(), p.y(), p.z());
  const int* d = c->GetComputedDisplayValue(scene_->renderer());
  return QPoint(d[0], d[1]);
}

void SceneView::on_clicked(QPoint display) {
  if (held_) return;  // the tables still show the previous data set
  if (const auto hit = pick(display)) {
    set_selected(hit);
    emit sample_picked(*hit);
  }
}

}  // namespace rotavg::widgets
