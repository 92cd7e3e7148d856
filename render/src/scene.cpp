// Scene's public calls: they check their arguments, change the scene's data
// (scene_data.hpp) and mark the figure for a rebuild at the next frame
// (scene_assembly.cpp). The camera's placement is scene_camera.cpp's.
#include "rotavg/render/scene.hpp"

#include <vtkCamera.h>
#include <vtkPointPicker.h>
#include <vtkRenderWindow.h>

#include <algorithm>
#include <stdexcept>

#include "legend_rows.hpp"
#include "rotavg/core/angles.hpp"
#include "rotavg/core/text.hpp"
#include "scene_camera.hpp"
#include "scene_impl.hpp"
#include "views.hpp"

namespace rotavg::render {

bool ball_suits(double cloud_radius) { return cloud_radius >= 0.5 * kPi; }

Scene::Scene() : impl_(std::make_unique<Impl>()) {}
Scene::~Scene() = default;

void Scene::set_data(const RotationSet& set, const std::vector<MethodResult>& results) {
  auto phi = std::make_shared<std::vector<Vec3>>();
  phi->reserve(set.size());
  double r = 0.0;
  for (const auto& q : set.rotations) {
    phi->push_back(rotvec_from_quat(q));
    r = std::max(r, phi->back().norm());
  }
  detail::SceneData& data = impl_->data;
  data.set = std::make_shared<const RotationSet>(set);
  data.results = std::make_shared<const std::vector<MethodResult>>(results);
  data.cloud_geometry = detail::make_cloud_geometry(*phi);
  data.phi = std::move(phi);
  data.radius = r;
  data.included.clear();
  data.outliers.clear();
  impl_->dirty = true;
}

void Scene::set_results(const std::vector<MethodResult>& results) {
  impl_->data.results = std::make_shared<const std::vector<MethodResult>>(results);
  impl_->dirty = true;
}

void Scene::set_included(std::vector<bool> included) {
  const std::size_t n = impl_->data.set->size();
  if (!included.empty() && included.size() != n)
    throw std::invalid_argument("Scene::set_included: " + std::to_string(included.size()) +
                                " flags for " + std::to_string(n) + " samples");
  impl_->data.included = std::move(included);
  impl_->dirty = true;
}

const std::vector<bool>& Scene::included() const { return impl_->data.included; }

void Scene::set_outliers(const OutlierFlags& flags) {
  detail::SceneData& data = impl_->data;
  if (flags.flagged.size() != data.set->size())
    throw std::invalid_argument("Scene::set_outliers: " + std::to_string(flags.flagged.size()) +
                                " flags for " + std::to_string(data.set->size()) + " samples");
  data.outliers.clear();
  for (std::size_t i = 0; i < flags.flagged.size(); ++i)
    if (flags.flagged[i]) data.outliers.push_back(i);
  data.outliers_test = detail::outlier_test(flags);
  impl_->dirty = true;
}

std::size_t Scene::outliers_crossed() const { return impl_->data.crossed_samples().size(); }

void Scene::set_options(const SceneOptions& options) {
  if (!(options.point_size > 0 && options.point_size <= max_point_size))
    throw std::invalid_argument("point size must be a number above 0 and at most " +
                                std::to_string(int(max_point_size)) + " (pixels)");
  if (!(options.axis_length > 0 && options.axis_length <= max_axis_length))
    throw std::invalid_argument("axis length must be a number above 0 and at most " +
                                std::to_string(int(max_axis_length)) +
                                " (multiples of the cloud radius)");
  impl_->data.options = options;
  // Titles come from file names too, which need not be UTF-8: every figure
  // format gets valid text.
  impl_->data.options.title = repair_text(options.title);
  impl_->dirty = true;
}

const SceneOptions& Scene::options() const { return impl_->data.options; }
vtkRenderer* Scene::renderer() const { return impl_->renderer; }

void Scene::add_to(vtkRenderWindow* window) const {
  window->SetNumberOfLayers(std::max(window->GetNumberOfLayers(), 2));
  window->AddRenderer(impl_->renderer);
  window->AddRenderer(impl_->front);
}

void Scene::remove_from(vtkRenderWindow* window) const {
  window->RemoveRenderer(impl_->front);
  window->RemoveRenderer(impl_->renderer);
}
double Scene::cloud_radius() const { return impl_->data.radius; }

void Scene::set_moving(bool moving) {
  impl_->moving = moving;
  if (impl_->cloud) impl_->cloud->set_moving(moving);
  if (impl_->dimmed) impl_->dimmed->set_moving(moving);
  if (impl_->crosses) impl_->crosses->set_moving(moving);
}

void Scene::reset_camera() { impl_->data.pending_view = std::string("iso"); }

void Scene::apply_view(std::string_view name) {
  detail::view_direction(name);  // validates
  impl_->data.pending_view = std::string(name);
}

void Scene::set_camera(const Vec3& position, const Vec3& focal, const Vec3& up) {
  detail::set_camera(impl_->renderer->GetActiveCamera(), position, focal, up);
  impl_->data.pending_view.reset();
}

std::optional<std::size_t> Scene::pick_sample(int x, int y) {
  if (!impl_->cloud || !impl_->renderer->GetRenderWindow()) return std::nullopt;
  vtkNew<vtkPointPicker> picker;
  picker->SetTolerance(0.01);
  picker->PickFromListOn();
  picker->AddPickList(impl_->cloud->actor());
  if (!picker->Pick(x, y, 0, impl_->renderer)) return std::nullopt;
  const vtkIdType id = picker->GetPointId();
  if (id < 0 || std::size_t(id) >= impl_->data.set->size()) return std::nullopt;
  return std::size_t(id);
}

std::unique_ptr<Scene> Scene::clone() const {
  auto copy = std::make_unique<Scene>();
  copy->impl_->data = impl_->data;  // the shared pointers: the point data stays shared
  copy->impl_->renderer->GetActiveCamera()->DeepCopy(impl_->renderer->GetActiveCamera());
  return copy;
}

}  // namespace rotavg::render
