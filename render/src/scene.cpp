// Scene: holds the data and options, builds the actors lazily at the first
// render after a change, and lays out text and the camera for the size of the
// window it is rendered in.
#include "rotavg/render/scene.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkMapper.h>
#include <vtkNew.h>
#include <vtkPointPicker.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "box_axes.hpp"
#include "figure_keys.hpp"
#include "rotavg/core/angles.hpp"
#include "rotavg/core/text.hpp"
#include "scene_actors.hpp"
#include "text_lines.hpp"
#include "vector_overlay.hpp"
#include "views.hpp"

namespace rotavg::render {

namespace {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}
}  // namespace

struct Scene::Impl {
  std::shared_ptr<const RotationSet> set = std::make_shared<RotationSet>();
  std::shared_ptr<const std::vector<MethodResult>> results =
      std::make_shared<std::vector<MethodResult>>();
  std::shared_ptr<const std::vector<Vec3>> phi = std::make_shared<std::vector<Vec3>>();
  double radius = 0.0;
  // One vertex per rotation vector, built with the data (off the GUI thread
  // when the GUI loads); every rebuild shares it.
  vtkSmartPointer<vtkPolyData> cloud_geometry = detail::make_cloud_geometry({});
  SceneOptions options;
  // The cloud's colour values and map of the last rebuild; the overlay's dots
  // for them are made at the first exporting frame (10^6 dots cost ~0.1 s).
  std::vector<double> cloud_values;
  vtkSmartPointer<vtkLookupTable> cloud_lut;
  bool cloud_dots_built = false;

  vtkNew<vtkRenderer> renderer;
  vtkNew<vtkCallbackCommand> on_start;
  bool dirty = true;
  std::optional<std::string> pending_view = std::string("iso");

  // Pieces whose size follows the window.
  vtkSmartPointer<vtkActor> cloud;
  std::vector<vtkSmartPointer<vtkActor>> lines;
  vtkSmartPointer<vtkActor> ball;
  std::unique_ptr<detail::TextLines> title, results_text, note;
  std::unique_ptr<detail::Legend> legend;
  std::unique_ptr<detail::ColorBar> bar;
  std::unique_ptr<detail::BoxAxes> axes;
  std::vector<vtkSmartPointer<vtkActor>> markers;
  vtkNew<detail::VectorOverlay> vectors;
  // Every prop the scene added, so a rebuild leaves props of others (the GUI's
  // highlights, say) in the renderer.
  std::vector<vtkSmartPointer<vtkProp>> owned;

  void add(vtkProp* prop) {
    owned.emplace_back(prop);
    renderer->AddViewProp(prop);
  }

  Impl() {
    // Coinciding averages (ri-m = ri-rv, eu-svd = eu-pd) are separated by
    // per-method depth offsets; VTK applies them only in this global mode.
    vtkMapper::SetResolveCoincidentTopologyToPolygonOffset();
    renderer->SetBackground(1, 1, 1);
    on_start->SetClientData(this);
    on_start->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
      static_cast<Impl*>(self)->prepare_frame();
    });
    renderer->AddObserver(vtkCommand::StartEvent, on_start);
  }
  // A window may still hold the renderer: it must not call back into us.
  ~Impl() { renderer->RemoveObserver(on_start); }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  const MethodResult* result(std::string_view id) const { return find_result(*results, id); }

  // Half-length of the method axis lines.
  double line_half_length() const {
    double r = radius;
    for (const auto& id : options.methods)
      if (const auto* m = result(id)) r = std::max(r, rotvec_from_quat(m->rotation).norm());
    return options.axis_length * std::max(r, 0.1 * kPi);
  }

  // Half-size of the axes box: the pi ball when it is shown, else the content.
  double axes_half() const {
    if (options.show_ball) return kPi;
    return std::max(line_half_length(), radius);
  }

  std::array<double, 6> bounds() const {
    const double h = std::max({line_half_length(), radius, axes_half()});
    return {-h, h, -h, h, -h, h};
  }

  // A cube whose circumscribed sphere just holds the figure (the axes box's
  // corners, the method lines, the cloud): ResetCamera frames that sphere.
  std::array<double, 6> fit_bounds() const {
    const double r = std::max({axes_half() * std::sqrt(3.0), line_half_length(), radius});
    const double h = r / std::sqrt(3.0);
    return {-h, h, -h, h, -h, h};
  }

  void rebuild();
  void add_cloud_dots();
  void prepare_frame();
  void fit_camera(const std::string& view);
  std::vector<double> scalars(std::string* bar_title) const;
};

std::vector<double> Scene::Impl::scalars(std::string* bar_title) const {
  const auto& s = *set;
  std::vector<double> v;
  switch (options.color_by) {
    case ColorBy::angle:
      *bar_title = "angle (rad)";
      v.reserve(s.size());
      for (const auto& p : *phi) v.push_back(p.norm());
      break;
    case ColorBy::index:
      *bar_title = "sample index";
      v.reserve(s.size());
      for (std::size_t i = 0; i < s.size(); ++i) v.push_back(double(i));
      break;
    case ColorBy::residual: {
      const auto* m = result(options.residual_method);
      if (!m || m->status == Status::failed || s.size() == 0) break;
      *bar_title = "residual to\n" + m->id + " (rad)";
      v = residual_angles(s, m->rotation);
      break;
    }
    case ColorBy::none:
      break;
  }
  return v;
}

void Scene::Impl::rebuild() {
  for (auto& prop : owned) renderer->RemoveViewProp(prop);
  owned.clear();
  lines.clear();
  cloud = nullptr;
  ball = nullptr;
  title.reset();
  results_text.reset();
  note.reset();
  legend.reset();
  bar.reset();
  axes.reset();
  markers.clear();
  vectors->geometry = {};

  if (options.show_ball) {
    ball = detail::make_ball(kPi);
    add(ball);
  }
  if (options.show_axes || options.show_grid) {
    axes = std::make_unique<detail::BoxAxes>(axes_half(), options.show_axes, options.show_grid);
    for (vtkProp* p : axes->props()) add(p);
  }

  std::string bar_title;
  const std::vector<double> values = scalars(&bar_title);
  vtkSmartPointer<vtkLookupTable> lut;
  if (!values.empty()) {
    auto [lo_it, hi_it] = std::minmax_element(values.begin(), values.end());
    double lo = *lo_it, hi = *hi_it;
    if (hi - lo < 1e-9) {  // one value: centre it on a readable range
      const double pad = options.color_by == ColorBy::index ? 0.5 : std::max(0.05, 0.05 * lo);
      lo -= pad;
      hi += pad;
    }
    lut = detail::make_colormap(lo, hi);
  }
  auto& vg = vectors->geometry;
  if (options.show_ball) {  // the ball's circles as segments, for vector export
    auto* data = vtkPolyData::SafeDownCast(ball->GetMapper()->GetInput());
    auto* cells = data->GetLines();
    const Rgb c{0.80, 0.82, 0.86};
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    cells->InitTraversal();
    while (cells->GetNextCell(n, ids))
      for (vtkIdType k = 0; k + 1 < n; ++k) {
        Vec3 a, b;
        data->GetPoint(ids[k], a.data());
        data->GetPoint(ids[k + 1], b.data());
        vg.segments.push_back({a, b, c, false});
      }
  }
  cloud_values = values;
  cloud_lut = lut;
  cloud_dots_built = false;  // the vector overlay's copy: only when exporting
  if (set->size() > 0) {
    cloud = detail::make_cloud(cloud_geometry, values, lut, options.point_size);
    add(cloud);
  }

  // Methods: marker at the average rotation vector and its axis line (Figs. 1, 4).
  std::vector<detail::LegendEntry> entries;  // figure_keys.hpp
  std::string results_lines;
  const double half = line_half_length();
  const double marker = 0.045 * (bounds()[1] - bounds()[0]) / 2;
  int layer = 0;
  for (const auto& id : options.methods) {
    const auto* m = result(id);
    if (!m) continue;
    ++layer;
    const auto* info = find_method(id);
    const std::string eq = info ? " (" + info->equation + ")" : "";
    if (m->status == Status::failed) {
      entries.push_back({id + eq + ": failed", method_color(id)});
      results_lines += id + ": failed";
      if (!m->message.empty()) results_lines += " (" + m->message + ")";
      results_lines += "\n";
      continue;
    }
    const AxisAngle aa = axis_angle_from_quat(m->rotation);
    const Vec3 v = rotvec_from_quat(m->rotation);
    markers.push_back(detail::make_marker(id, v, marker, layer));
    add(markers.back());
    vg.dots.push_back({v, method_color(id), 0.0, true});
    vg.marker_radius_world.push_back(0.5 * marker);
    if (aa.angle > 1e-12) {
      lines.push_back(detail::make_axis_line(aa.axis, half, method_color(id), layer));
      add(lines.back());
      constexpr int pieces = 24;  // short pieces sort well against the points
      for (int k = 0; k < pieces; ++k) {
        const Vec3 a = (-1 + 2.0 * k / pieces) * half * aa.axis;
        const Vec3 b = (-1 + 2.0 * (k + 1) / pieces) * half * aa.axis;
        vg.segments.push_back({a, b, method_color(id), true});
      }
    }
    entries.push_back(
        {id + eq + (m->status == Status::ok ? "" : ": not converged"), method_color(id)});
    results_lines += id + ": " + fixed(aa.angle, 4) + " rad (" + fixed(aa.angle * 180 / kPi, 2) +
                     " deg) about [" + fixed(aa.axis.x(), 4) + ", " + fixed(aa.axis.y(), 4) + ", " +
                     fixed(aa.axis.z(), 4) + "]\n";
  }

  if (options.show_legend && !entries.empty()) {
    legend = std::make_unique<detail::Legend>(entries);
    for (vtkProp* p : legend->props()) add(p);
  }
  if (options.show_legend && lut) {
    bar = std::make_unique<detail::ColorBar>(lut, bar_title,
                                             options.color_by == ColorBy::index ? "%.0f" : "%.3f");
    for (vtkProp* p : bar->props()) add(p);
  }
  if (options.show_legend && set->size() > 0) {
    note = std::make_unique<detail::TextLines>(
        // No '|' here: VTK takes it for math text and GL2PS would get paths.
        "Points: rotation vectors phi = angle * axis, angle <= pi. Near angle pi (antipodal "
        "shell),\nphi and -phi (2 pi - angle) / angle are the same rotation; points stay at "
        "their phi.",
        0.01, 0.935, true);
    for (const auto& a : note->actors()) add(a);
  }
  if (!options.title.empty()) {
    title = std::make_unique<detail::TextLines>(options.title, 0.5, 0.985, true, 1);
    title->set_bold();
    for (const auto& a : title->actors()) add(a);
  }
  if (options.show_results_text && !results_lines.empty()) {
    results_lines.pop_back();
    results_text = std::make_unique<detail::TextLines>(results_lines, 0.01, 0.01, false);
    results_text->set_courier();
    for (const auto& a : results_text->actors()) add(a);
  }
  add(vectors);
  dirty = false;
}

void Scene::Impl::add_cloud_dots() {
  auto& vg = vectors->geometry;
  std::vector<detail::VectorGeometry::Dot> dots;
  dots.reserve(phi->size() + vg.dots.size());
  for (std::size_t i = 0; i < phi->size(); ++i) {
    Rgb c = cloud_color();
    if (cloud_lut) cloud_lut->GetColor(cloud_values[i], &c.r);
    dots.push_back({(*phi)[i], c, options.point_size / 2, false});
  }
  // The cloud first, under the markers where depths tie.
  dots.insert(dots.end(), vg.dots.begin(), vg.dots.end());
  vg.dots = std::move(dots);
  vg.marker_radius_world.insert(vg.marker_radius_world.begin(), phi->size(), 0.0);
  cloud_dots_built = true;
}

void Scene::Impl::prepare_frame() {
  if (dirty) rebuild();
  const int* size = renderer->GetSize();
  const double unit = std::max(1.0, std::min(size[0] / (4.0 / 3.0), double(size[1])));
  auto font = [&](double f) { return std::max(9, int(std::lround(f * unit))); };
  const bool exporting = detail::VectorOverlay::exporting();
  if (exporting && !cloud_dots_built) add_cloud_dots();
  if (results_text) results_text->layout(renderer, font(0.02), exporting);
  if (note) note->layout(renderer, font(0.016), exporting);
  if (title) title->layout(renderer, font(0.034), exporting);
  vectors->geometry.keys.clear();
  if (legend) {
    legend->layout(renderer, font(0.02));
    legend->set_shapes_visible(!exporting);
    for (const auto& r : legend->shapes().rects()) vectors->geometry.keys.push_back(r);
  }
  if (bar) {
    bar->layout(renderer, font(0.022), font(0.02), exporting);
    bar->set_shapes_visible(!exporting);
    for (const auto& r : bar->shapes().rects()) vectors->geometry.keys.push_back(r);
  }
  const double line_width = std::max(2.0, std::round(unit / 400));
  const double ball_width = std::max(1.0, std::round(unit / 1200));
  for (auto& l : lines) l->GetProperty()->SetLineWidth(line_width);
  if (ball) ball->GetProperty()->SetLineWidth(ball_width);
  // Points keep their pixel size up to window-sized views and grow with
  // larger exports, so a 4000-pixel figure looks like the screen, only finer.
  const double point_scale = std::max(1.0, unit / 900);
  if (cloud) cloud->GetProperty()->SetPointSize(options.point_size * point_scale);
  vectors->geometry.point_scale = point_scale;
  vectors->geometry.line_width_px = line_width;
  vectors->geometry.ball_width_px = ball_width;
  // While GL2PS exports, the vector overlay draws these; the raster under it
  // (the exporter's background pass) must not have them too.
  const bool show_raster = !exporting;
  if (cloud) cloud->SetVisibility(show_raster);
  if (ball) ball->SetVisibility(show_raster);
  for (auto& l : lines) l->SetVisibility(show_raster);
  for (auto& m : markers) m->SetVisibility(show_raster);
  // Shift the 3-D figure left and up, clear of the legend and the note, and
  // up again over the results text at the bottom.
  const bool overlays = options.show_legend;
  const double results_height =  // fraction of the window
      results_text && size[1] > 0
          ? 1.2 * font(0.02) * double(results_text->actors().size()) / size[1] + 0.02
          : 0.0;
  renderer->GetActiveCamera()->SetWindowCenter(overlays ? 0.14 : 0.0,
                                               (overlays ? -0.1 : 0.0) - results_height);
  if (pending_view) {
    fit_camera(*pending_view);
    if (results_height > 0) renderer->GetActiveCamera()->Zoom(1.0 - results_height);
    pending_view.reset();
  }
  if (axes) {  // after the camera: the box's layout depends on the view
    axes->update(renderer, font(0.019), line_width);
    axes->set_lines_visible(show_raster);
    vectors->geometry.axes_width_px = std::max(1.0, 0.5 * line_width);
    vectors->geometry.axes.clear();
    for (const auto& seg : axes->segments())
      vectors->geometry.axes.push_back(
          {seg.a, seg.b, seg.grid ? detail::BoxAxes::grid_color() : detail::BoxAxes::axis_color(),
           seg.grid});
  }
  auto b = bounds();
  renderer->ResetCameraClippingRange(b.data());
}

void Scene::Impl::fit_camera(const std::string& view) {
  const detail::ViewDirection d = detail::view_direction(view);
  auto* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(0, 0, 0);
  camera->SetPosition(d.towards_camera.data());
  camera->SetViewUp(d.up.data());
  camera->SetViewAngle(30);
  // An axis view is a projection onto a coordinate plane, read like a 2-D
  // plot: parallel, so the box's front and back faces (and the ball) coincide.
  camera->SetParallelProjection(view != "iso");
  auto b = fit_bounds();
  renderer->ResetCamera(b.data());
  if (camera->GetParallelProjection()) {
    // The plane's own extent, not a sphere: the box's square, the method
    // lines' projections and the cloud.
    const Vec3 up = d.up.normalized(), right = d.towards_camera.cross(d.up).normalized();
    const double h = axes_half();
    double half_h = std::max(h, radius), half_w = half_h;
    const double length = line_half_length();
    for (const auto& id : options.methods)
      if (const auto* m = result(id)) {
        const Vec3 phi = rotvec_from_quat(m->rotation);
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
  impl_->set = std::make_shared<const RotationSet>(set);
  impl_->results = std::make_shared<const std::vector<MethodResult>>(results);
  impl_->cloud_geometry = detail::make_cloud_geometry(*phi);
  impl_->phi = std::move(phi);
  impl_->radius = r;
  impl_->dirty = true;
}

void Scene::set_options(const SceneOptions& options) {
  if (!(options.point_size > 0 && options.point_size <= max_point_size))
    throw std::invalid_argument("point size must be a number above 0 and at most " +
                                std::to_string(int(max_point_size)) + " (pixels)");
  if (!(options.axis_length > 0 && options.axis_length <= max_axis_length))
    throw std::invalid_argument("axis length must be a number above 0 and at most " +
                                std::to_string(int(max_axis_length)) +
                                " (multiples of the cloud radius)");
  impl_->options = options;
  // Titles come from file names too, which need not be UTF-8: every figure
  // format gets valid text.
  impl_->options.title = repair_text(options.title);
  impl_->dirty = true;
}

const SceneOptions& Scene::options() const { return impl_->options; }
vtkRenderer* Scene::renderer() const { return impl_->renderer; }
double Scene::cloud_radius() const { return impl_->radius; }

void Scene::reset_camera() { impl_->pending_view = std::string("iso"); }

void Scene::apply_view(std::string_view name) {
  detail::view_direction(name);  // validates
  impl_->pending_view = std::string(name);
}

void Scene::set_camera(const Vec3& position, const Vec3& focal, const Vec3& up) {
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
  auto* camera = impl_->renderer->GetActiveCamera();
  camera->SetPosition(position.data());
  camera->SetFocalPoint(focal.data());
  camera->SetViewUp(up.data());
  camera->OrthogonalizeViewUp();
  camera->ParallelProjectionOff();
  impl_->pending_view.reset();
}

std::optional<std::size_t> Scene::pick_sample(int x, int y) {
  if (!impl_->cloud || !impl_->renderer->GetRenderWindow()) return std::nullopt;
  vtkNew<vtkPointPicker> picker;
  picker->SetTolerance(0.01);
  picker->PickFromListOn();
  picker->AddPickList(impl_->cloud);
  if (!picker->Pick(x, y, 0, impl_->renderer)) return std::nullopt;
  const vtkIdType id = picker->GetPointId();
  if (id < 0 || std::size_t(id) >= impl_->set->size()) return std::nullopt;
  return std::size_t(id);
}

std::unique_ptr<Scene> Scene::clone() const {
  auto copy = std::make_unique<Scene>();
  copy->impl_->set = impl_->set;
  copy->impl_->results = impl_->results;
  copy->impl_->phi = impl_->phi;
  copy->impl_->cloud_geometry = impl_->cloud_geometry;
  copy->impl_->radius = impl_->radius;
  copy->impl_->options = impl_->options;
  copy->impl_->pending_view = impl_->pending_view;
  copy->impl_->renderer->GetActiveCamera()->DeepCopy(impl_->renderer->GetActiveCamera());
  return copy;
}

}  // namespace rotavg::render
