// Scene: holds the data and options, builds the figure's parts (scene_part.hpp)
// lazily at the first render after a change, and before every frame places the
// camera and has each part lay itself out for the size of the window it is
// rendered in, and, in vector export, hand the overlay its shapes.
#include "rotavg/render/scene.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkMapper.h>
#include <vtkNew.h>
#include <vtkPointPicker.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <stdexcept>

#include "box_axes.hpp"
#include "confidence_part.hpp"
#include "figure_keys.hpp"
#include "outlier_crosses.hpp"
#include "rotavg/core/angles.hpp"
#include "rotavg/core/text.hpp"
#include "scene_actors.hpp"
#include "scene_part.hpp"
#include "text_lines.hpp"
#include "vector_overlay.hpp"
#include "vector_text.hpp"
#include "views.hpp"
#include "world_parts.hpp"

namespace rotavg::render {

namespace {

std::string fixed(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// Two significant digits, as the legend quotes a size: 4.5, 0.012.
std::string significant(double v, int digits) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

// At most this many samples flagged as outliers are crossed (every k-th of more).
constexpr std::size_t kMostCrosses = 5000;

// No '|' here: VTK takes it for math text and GL2PS would get paths.
constexpr const char* kNote =
    "Points: rotation vectors \u03c6 = \u03b8\u00b7axis, \u03b8 \u2264 \u03c0. Near \u03b8 = "
    "\u03c0 (the antipodal shell),\n\u03c6 and \u2212\u03c6(2\u03c0 \u2212 \u03b8)/\u03b8 are "
    "the same rotation; points stay at their \u03c6.";

// What the figure shows of the methods in SceneOptions::methods that have a
// result: the averages drawn (not the failed ones), a legend entry and a line
// of the results text each.
struct MethodRows {
  std::vector<detail::Average> drawn;
  std::vector<detail::LegendEntry> legend;
  std::string results;
};

}  // namespace

struct Scene::Impl {
  std::shared_ptr<const RotationSet> set = std::make_shared<RotationSet>();
  std::shared_ptr<const std::vector<MethodResult>> results =
      std::make_shared<std::vector<MethodResult>>();
  std::shared_ptr<const std::vector<Vec3>> phi = std::make_shared<std::vector<Vec3>>();
  double radius = 0.0;
  std::vector<bool> included;         // empty: every sample is averaged (set_included)
  std::vector<std::size_t> outliers;  // flagged samples (set_outliers)
  std::string outliers_test;          // how they were flagged, for the legend
  // One vertex per rotation vector, built with the data (off the GUI thread
  // when the GUI loads); every rebuild shares it.
  vtkSmartPointer<vtkPolyData> cloud_geometry = detail::make_cloud_geometry({});
  SceneOptions options;

  vtkNew<vtkRenderer> renderer;
  // Layer 1, the same camera, its own depth buffer: the parts drawn over the
  // rest (ScenePart::in_front).
  vtkNew<vtkRenderer> front;
  vtkNew<vtkCallbackCommand> on_start;
  bool dirty = true;
  std::optional<std::string> pending_view = std::string("iso");

  // The figure's parts in drawing order, and two of them by name.
  std::vector<std::unique_ptr<detail::ScenePart>> parts;
  detail::Cloud* cloud = nullptr;             // picked
  detail::Cloud* dimmed = nullptr;            // the samples left out (set_included)
  bool moving = false;                        // the camera moves (set_moving)
  detail::TextLines* results_text = nullptr;  // the camera makes room for it
  vtkNew<detail::VectorOverlay> vectors;      // the parts' shapes, in vector export

  template <class Part>
  Part* add(std::unique_ptr<Part> part) {
    Part* raw = part.get();
    parts.push_back(std::move(part));
    return raw;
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
    front->SetLayer(1);
    front->InteractiveOff();
    front->SetActiveCamera(renderer->GetActiveCamera());
  }
  // A window may still hold the renderer: it must not call back into us.
  ~Impl() { renderer->RemoveObserver(on_start); }
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  const MethodResult* result(std::string_view id) const { return find_result(*results, id); }

  // The flagged samples crossed: all, or every k-th of thousands (they would
  // be a smear, rebuilt at each camera move); none while show_outliers is off.
  std::size_t crossing_step() const { return (outliers.size() + kMostCrosses - 1) / kMostCrosses; }
  std::vector<std::size_t> crossed_samples() const {
    if (!options.show_outliers || outliers.empty()) return {};
    std::vector<std::size_t> shown;
    for (std::size_t j = 0; j < outliers.size(); j += crossing_step()) shown.push_back(outliers[j]);
    return shown;
  }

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
  void prepare_frame();
  // Text re-encoded while a PDF or EPS is written, and restored after.
  void encode_texts(detail::TextEncoding encoding);
  std::map<vtkTextActor*, std::pair<std::string, std::string>> encoded;  // original, encoded
  void place_camera(const detail::FrameMetrics& metrics);
  void fit_camera(const std::string& view);
  MethodRows method_rows() const;
  std::string confidence_note(const MethodRows& rows) const;
  // Lines and markers that lie on one another: dashes in turn, a legend note.
  static void share_coinciding(MethodRows& rows);
};

// The legend's word on the regions drawn: their level and kind, and which
// average has none.
std::string Scene::Impl::confidence_note(const MethodRows& rows) const {
  const Confidence* any = nullptr;
  std::string without, wide, largest_id;
  double largest = 0;
  for (const detail::Average& a : rows.drawn) {
    const MethodResult* m = result(a.id);
    if (m && m->confidence) {
      any = &*m->confidence;
      if (any->semi_axes(0) >= largest) largest = any->semi_axes(0), largest_id = a.id;
      if (to_degrees(any->axis_cone) > detail::kWidestConeDeg)
        wide += (wide.empty() ? "" : ", ") + a.id;
    } else {
      without += (without.empty() ? "" : ", ") + a.id;
    }
  }
  if (!any) return {};
  std::string note = "Shaded: " + fixed(100 * any->level, 0) + "% " + to_string(any->kind) +
                     " confidence regions of the averages (largest semi-axis " +
                     significant(to_degrees(largest), 2) + "°, " + largest_id +
                     "); thin lines: the cones of their axes";
  if (!without.empty()) note += "; none for " + without;
  if (!wide.empty())
    note += "; axis cone > " + fixed(detail::kWidestConeDeg, 0) + "° not drawn: " + wide;
  return note;
}

namespace {

// "2nd", "3rd", "10th", "21st": for "every 10th of the samples".
std::string ordinal(std::size_t k) {
  const std::size_t tens = k % 100, ones = k % 10;
  const char* suffix = (tens >= 11 && tens <= 13) ? "th"
                       : ones == 1                ? "st"
                       : ones == 2                ? "nd"
                       : ones == 3                ? "rd"
                                                  : "th";
  return std::to_string(k) + suffix;
}

}  // namespace

MethodRows Scene::Impl::method_rows() const {
  MethodRows rows;
  int layer = 0;
  const bool hinge_drawn = std::find(options.methods.begin(), options.methods.end(),
                                     "hinge-axis") != options.methods.end();
  for (const auto& id : options.methods) {
    const auto* m = result(id);
    if (!m) continue;
    ++layer;
    const auto* info = find_method(id);
    const std::string eq = info ? " (" + info->equation + ")" : "";
    if (m->status == Status::failed) {
      rows.legend.push_back({id + eq + ": failed", method_color(id)});
      rows.results += id + ": failed";
      if (!m->message.empty()) rows.results += " (" + m->message + ")";
      rows.results += "\n";
      continue;
    }
    if (m->axis_only) {  // a line through the origin, its own legend entry, no angle
      rows.drawn.push_back({id, m->rotation, layer, 0, 1, m->axis_only});
      const Vec3& a = *m->axis_only;
      rows.legend.push_back({id + eq + ": axis only", method_color(id)});
      rows.results += id + ": axis [" + fixed(a.x(), 4) + ", " + fixed(a.y(), 4) + ", " +
                      fixed(a.z(), 4) + "] (no angle)\n";
      continue;
    }
    rows.drawn.push_back({id, m->rotation, layer});
    const AxisAngle aa = axis_angle_from_quat(m->rotation);
    // With the hinge axis drawn, each average's legend says how far its axis is from it.
    const std::optional<double> to_hinge =
        hinge_drawn ? angle_to_hinge_axis(*results, *m) : std::nullopt;
    rows.legend.push_back(
        {id + eq + (m->status == Status::ok ? "" : ": not converged") +
             (to_hinge ? ", " + fixed(to_degrees(*to_hinge), 3) + "° to hinge" : std::string()),
         method_color(id)});
    rows.results += id + ": " + fixed(aa.angle, 4) + " rad (" + fixed(aa.angle * 180 / kPi, 2) +
                    " deg) about [" + fixed(aa.axis.x(), 4) + ", " + fixed(aa.axis.y(), 4) + ", " +
                    fixed(aa.axis.z(), 4) + "]\n";
  }
  if (!rows.results.empty()) rows.results.pop_back();
  share_coinciding(rows);
  if (const std::string note = confidence_note(rows); !note.empty())
    rows.legend.push_back({note, {}, false});
  if (!included.empty()) {
    const std::size_t k = std::size_t(std::count(included.begin(), included.end(), true));
    rows.legend.push_back({std::to_string(k) + " of " + std::to_string(included.size()) +
                               " samples averaged; grey: the " +
                               std::to_string(included.size() - k) + " left out",
                           excluded_color()});
  }
  return rows;
}

void Scene::Impl::share_coinciding(MethodRows& rows) {
  auto& drawn = rows.drawn;
  const std::size_t n = drawn.size();
  std::vector<Vec3> axis;
  for (const auto& a : drawn)
    axis.push_back(a.axis_only ? *a.axis_only : axis_angle_from_quat(a.rotation).axis);
  // The members of group g: their ids, or "all N" (and "" for one alone).
  auto names = [&](const std::vector<int>& group, int g) {
    std::string out;
    std::size_t count = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (group[i] == g) out += (count++ ? ", " : "") + drawn[i].id;
    if (count < 2) return std::string();
    return count == n && n > 2 ? "all " + std::to_string(n) : out;
  };
  // Lines through the origin: +axis and -axis are one line.
  const std::vector<int> lines =
      detail::groups_within(n, detail::kSameAxisDeg, [&](auto i, auto j) {
        return to_degrees(std::acos(std::min(1.0, std::abs(axis[i].dot(axis[j])))));
      });
  std::vector<std::string> notes;
  for (int g = 0; g < int(n); ++g) {
    int share = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (lines[i] == g) ++share;
    if (share < 2) continue;
    int slot = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (lines[i] == g) drawn[i].slot = slot++, drawn[i].share = share;
    notes.push_back("Axes within " + fixed(detail::kSameAxisDeg, 1) +
                    "°, dashed in turn: " + names(lines, g));
  }
  const std::vector<int> same =
      detail::groups_within(n, detail::kSameAverageDeg, [&](auto i, auto j) {
        // An axis-only result has no rotation: it shares no marker.
        if (drawn[i].axis_only || drawn[j].axis_only) return 360.0;
        return to_degrees(geodesic_distance(drawn[i].rotation, drawn[j].rotation));
      });
  std::string groups;
  for (int g = 0; g < int(n); ++g) {
    const std::string members = names(same, g);
    if (!members.empty()) groups += (groups.empty() ? "" : "; ") + members;
  }
  if (!groups.empty())
    notes.push_back("Same average within " + fixed(detail::kSameAverageDeg, 2) + "°: " + groups);
  for (const auto& note : notes) rows.legend.push_back({note, {}, false});
}

void Scene::Impl::rebuild() {
  // Only the scene's own props: others (the GUI's highlights, say) stay.
  for (const auto& part : parts)
    for (vtkProp* p : part->props()) (part->in_front() ? front : renderer)->RemoveViewProp(p);
  renderer->RemoveViewProp(vectors);
  encoded.clear();
  parts.clear();
  cloud = nullptr;
  dimmed = nullptr;
  results_text = nullptr;

  const MethodResult* residual_to =
      options.color_by == ColorBy::residual ? result(options.residual_method) : nullptr;
  const detail::CloudColours colours =
      detail::cloud_colours(*set, *phi, options.color_by, residual_to, included);
  MethodRows rows = method_rows();
  const bool legend = options.show_legend;
  if (options.show_ball) add(std::make_unique<detail::Ball>(kPi));
  if (options.show_axes || options.show_grid)
    add(std::make_unique<detail::BoxAxes>(axes_half(), options.show_axes, options.show_grid));
  // A figure of at most max_points samples draws every k-th of the averaged
  // ones and of those left out (SceneOptions::max_points).
  const std::size_t n = set->size();
  const std::size_t k = options.max_points > 0 && n > options.max_points
                            ? (n + options.max_points - 1) / options.max_points
                            : 1;
  std::shared_ptr<std::vector<std::size_t>> kept;  // null: all
  std::size_t drawn = n;
  if (!included.empty() || k > 1) {
    // The samples left out first, smaller and grey, under the others.
    kept = std::make_shared<std::vector<std::size_t>>();
    auto out = std::make_shared<std::vector<std::size_t>>();
    std::size_t seen_kept = 0, seen_out = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const bool in = included.empty() || included[i];
      if ((in ? seen_kept++ : seen_out++) % k == 0) (in ? kept : out)->push_back(i);
    }
    drawn = kept->size() + out->size();
    if (!out->empty()) {
      dimmed =
          add(std::make_unique<detail::Cloud>(cloud_geometry, phi, std::vector<double>{}, nullptr,
                                              0.7 * options.point_size, out, excluded_color()));
      dimmed->set_behind();
      dimmed->set_moving(moving);
    }
  }
  if (n > 0)
    cloud = add(std::make_unique<detail::Cloud>(cloud_geometry, phi, colours.values, colours.lut,
                                                options.point_size, kept));
  if (cloud) cloud->set_moving(moving);
  if (k > 1) {
    rows.legend.push_back({"Every " + ordinal(k) + " of the " + std::to_string(n) +
                               " samples drawn (" + std::to_string(drawn) +
                               "); the averages are of all",
                           {},
                           false});
  }
  if (std::vector<std::size_t> shown = crossed_samples(); !shown.empty()) {
    const std::size_t step = crossing_step();
    add(std::make_unique<detail::OutlierCrosses>(phi, std::move(shown), options.point_size));
    const std::string count = std::to_string(outliers.size());
    // Short beside the swatch (the legend fits its widest entry); the test in a note.
    rows.legend.push_back({count + (outliers.size() == 1 ? " outlier" : " outliers") + ", crossed" +
                               (step > 1 ? " (every " + ordinal(step) + ")" : std::string()),
                           detail::outlier_color()});
    rows.legend.push_back({"Outliers: " + outliers_test, {}, false});
  }
  std::vector<detail::RegionToDraw> regions;
  for (const detail::Average& a : rows.drawn)
    if (const MethodResult* m = result(a.id); m && m->confidence)
      regions.push_back({a.id, a.rotation, *m->confidence});
  const double width = bounds()[1] - bounds()[0];
  double marker = 0.045 * width / 2;
  // Where regions are drawn the markers fit inside the smallest (down to a
  // dot), so that zooming in shows each region around its average.
  for (const detail::RegionToDraw& r : regions)
    marker = std::min(marker, std::max(0.002 * width, 0.4 * r.region.semi_axes(2)));
  if (!regions.empty())
    add(std::make_unique<detail::ConfidenceRegions>(regions, line_half_length()));
  add(std::make_unique<detail::Averages>(rows.drawn, line_half_length(), marker));
  const detail::Legend* key = nullptr;
  if (legend && !rows.legend.empty()) key = add(std::make_unique<detail::Legend>(rows.legend));
  if (legend && colours.lut)
    add(std::make_unique<detail::ColorBar>(colours.lut, colours.title, colours.ticks, key));
  if (options.show_note && set->size() > 0)
    add(std::make_unique<detail::TextLines>(kNote, 0.01, 0.935, true, 0.016));
  if (!options.title.empty())
    add(std::make_unique<detail::TextLines>(options.title, 0.5, 0.985, true, 0.034, 1))->set_bold();
  if (options.show_results_text && !rows.results.empty()) {
    results_text = add(std::make_unique<detail::TextLines>(rows.results, 0.01, 0.01, false, 0.02));
    results_text->set_courier();
  }
  for (const auto& part : parts)
    for (vtkProp* p : part->props()) (part->in_front() ? front : renderer)->AddViewProp(p);
  renderer->AddViewProp(vectors);
  dirty = false;
}

void Scene::Impl::prepare_frame() {
  if (dirty) rebuild();
  const auto metrics = detail::FrameMetrics::of(renderer);
  place_camera(metrics);
  // While GL2PS exports, the vector overlay draws the parts' shapes; the
  // raster under it (the exporter's background pass) must not have them too.
  const bool raster = !detail::VectorOverlay::exporting();
  for (const auto& part : parts) {
    part->layout(renderer, metrics);
    part->set_raster_visible(raster);
  }
  std::vector<detail::ScreenBox> keys;
  for (const auto& part : parts) part->add_footprint(renderer, keys);
  for (const auto& part : parts) part->keep_clear(renderer, keys);
  encode_texts(raster ? detail::TextEncoding::utf8 : detail::vector_text_encoding());
  if (detail::VectorOverlay::capturing()) {
    vectors->geometry = {};
    for (const auto& part : parts) part->add_vector_geometry(vectors->geometry);
  }
  auto b = bounds();
  renderer->ResetCameraClippingRange(b.data());
}

void Scene::Impl::encode_texts(detail::TextEncoding encoding) {
  if (encoding == detail::TextEncoding::utf8) {
    for (const auto& [actor, text] : encoded)
      if (text.second == actor->GetInput()) actor->SetInput(text.first.c_str());
    encoded.clear();
    return;
  }
  for (const auto& part : parts)
    for (vtkProp* p : part->props()) {
      auto* actor = vtkTextActor::SafeDownCast(p);
      if (!actor || !actor->GetInput()) continue;
      const std::string now = actor->GetInput();
      const auto it = encoded.find(actor);
      if (it != encoded.end() && it->second.second == now) continue;  // done this export
      const std::string out = detail::encode_text(now, encoding);
      encoded[actor] = {now, out};
      actor->SetInput(out.c_str());
    }
}

void Scene::Impl::place_camera(const detail::FrameMetrics& metrics) {
  // Shift the 3-D figure left and up, clear of the legend and the note, and
  // up again over the results text at the bottom.
  const bool keys = options.show_legend;  // at the right
  const bool top_text = options.show_note || !options.title.empty();
  const double results_height =  // fraction of the window
      results_text && metrics.height > 0 ? results_text->height(metrics) + 0.02 : 0.0;
  renderer->GetActiveCamera()->SetWindowCenter(keys ? 0.14 : 0.0,
                                               (top_text ? -0.1 : 0.0) - results_height);
  if (pending_view) {
    fit_camera(*pending_view);
    if (results_height > 0) renderer->GetActiveCamera()->Zoom(1.0 - results_height);
    pending_view.reset();
  }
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
  impl_->included.clear();
  impl_->outliers.clear();
  impl_->dirty = true;
}

void Scene::set_results(const std::vector<MethodResult>& results) {
  impl_->results = std::make_shared<const std::vector<MethodResult>>(results);
  impl_->dirty = true;
}

void Scene::set_included(std::vector<bool> included) {
  if (!included.empty() && included.size() != impl_->set->size())
    throw std::invalid_argument("Scene::set_included: " + std::to_string(included.size()) +
                                " flags for " + std::to_string(impl_->set->size()) + " samples");
  impl_->included = std::move(included);
  impl_->dirty = true;
}

const std::vector<bool>& Scene::included() const { return impl_->included; }

void Scene::set_outliers(const OutlierFlags& flags) {
  if (flags.flagged.size() != impl_->set->size())
    throw std::invalid_argument("Scene::set_outliers: " + std::to_string(flags.flagged.size()) +
                                " flags for " + std::to_string(impl_->set->size()) + " samples");
  impl_->outliers.clear();
  for (std::size_t i = 0; i < flags.flagged.size(); ++i)
    if (flags.flagged[i]) impl_->outliers.push_back(i);
  char test[160];
  std::snprintf(test, sizeof test, "residual to %s > %.3g \xCF\x83, level %g", flags.method.c_str(),
                flags.threshold, flags.level);
  impl_->outliers_test = test;
  impl_->dirty = true;
}

std::size_t Scene::outliers_crossed() const { return impl_->crossed_samples().size(); }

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

void Scene::add_to(vtkRenderWindow* window) const {
  window->SetNumberOfLayers(std::max(window->GetNumberOfLayers(), 2));
  window->AddRenderer(impl_->renderer);
  window->AddRenderer(impl_->front);
}

void Scene::remove_from(vtkRenderWindow* window) const {
  window->RemoveRenderer(impl_->front);
  window->RemoveRenderer(impl_->renderer);
}
double Scene::cloud_radius() const { return impl_->radius; }

void Scene::set_moving(bool moving) {
  impl_->moving = moving;
  if (impl_->cloud) impl_->cloud->set_moving(moving);
  if (impl_->dimmed) impl_->dimmed->set_moving(moving);
}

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
  picker->AddPickList(impl_->cloud->actor());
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
  copy->impl_->included = impl_->included;
  copy->impl_->outliers = impl_->outliers;
  copy->impl_->outliers_test = impl_->outliers_test;
  copy->impl_->options = impl_->options;
  copy->impl_->pending_view = impl_->pending_view;
  copy->impl_->renderer->GetActiveCamera()->DeepCopy(impl_->renderer->GetActiveCamera());
  return copy;
}

}  // namespace rotavg::render
