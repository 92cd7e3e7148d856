// The figure's parts: Scene::Impl::rebuild lists them in drawing order from
// the scene's data and legend rows (legend_rows.hpp), lazily at the first
// frame after a change; before every frame the camera is placed
// (scene_camera.hpp) and each part lays itself out for the window's size and,
// in vector export, hands the overlay its shapes.
#include <vtkMapper.h>

#include <algorithm>

#include "box_axes.hpp"
#include "confidence_part.hpp"
#include "figure_keys.hpp"
#include "legend_rows.hpp"
#include "outlier_crosses.hpp"
#include "rotavg/core/angles.hpp"
#include "scene_camera.hpp"
#include "scene_impl.hpp"

namespace rotavg::render {

namespace {

// No '|' here: VTK takes it for math text and GL2PS would get paths.
constexpr const char* kNote =
    "Points: rotation vectors \u03c6 = \u03b8\u00b7axis, \u03b8 \u2264 \u03c0. Near \u03b8 = "
    "\u03c0 (the antipodal shell),\n\u03c6 and \u2212\u03c6(2\u03c0 \u2212 \u03b8)/\u03b8 are "
    "the same rotation; points stay at their \u03c6.";

}  // namespace

Scene::Impl::Impl() {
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

Scene::Impl::~Impl() { renderer->RemoveObserver(on_start); }

void Scene::Impl::rebuild() {
  // Only the scene's own props: others (the GUI's highlights, say) stay.
  for (const auto& part : parts)
    for (vtkProp* p : part->props()) (part->in_front() ? front : renderer)->RemoveViewProp(p);
  renderer->RemoveViewProp(vectors);
  encoded.clear();
  parts.clear();
  cloud = nullptr;
  dimmed = nullptr;
  crosses = nullptr;
  results_text = nullptr;

  const SceneOptions& options = data.options;
  const auto& phi = data.phi;
  const std::vector<bool>& included = data.included;
  const MethodResult* residual_to =
      options.color_by == ColorBy::residual ? data.result(options.residual_method) : nullptr;
  const detail::CloudColours colours =
      detail::cloud_colours(*data.set, *phi, options.color_by, residual_to, included);
  detail::MethodRows rows = detail::method_rows(options.methods, *data.results, included);
  const bool legend = options.show_legend;
  if (options.show_ball) add(std::make_unique<detail::Ball>(kPi));
  if (options.show_axes || options.show_grid)
    add(std::make_unique<detail::BoxAxes>(data.axes_half(), options.show_axes, options.show_grid));
  // A figure of at most max_points samples draws every k-th of the averaged
  // ones and of those left out (SceneOptions::max_points).
  const std::size_t n = data.set->size();
  const std::size_t k = data.thinning_step();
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
      dimmed = add(std::make_unique<detail::Cloud>(data.cloud_geometry, phi, std::vector<double>{},
                                                   nullptr, 0.7 * options.point_size, out,
                                                   excluded_color()));
      dimmed->set_behind();
      dimmed->set_moving(moving);
    }
  }
  if (n > 0)
    cloud = add(std::make_unique<detail::Cloud>(data.cloud_geometry, phi, colours.values,
                                                colours.lut, options.point_size, kept));
  if (cloud) cloud->set_moving(moving);
  if (k > 1) rows.legend.push_back(detail::thinning_note(k, n, drawn));
  if (std::vector<std::size_t> shown = data.crossed_samples(); !shown.empty()) {
    const std::size_t crossed = shown.size();
    // While the camera moves, thinned as the cloud's preview.
    const std::size_t preview =
        drawn > 2 * detail::Cloud::kPreviewPoints
            ? (drawn + detail::Cloud::kPreviewPoints - 1) / detail::Cloud::kPreviewPoints
            : 1;
    crosses = add(std::make_unique<detail::OutlierCrosses>(phi, std::move(shown),
                                                           options.point_size, preview));
    crosses->set_moving(moving);
    for (detail::LegendEntry& row :
         detail::outlier_rows(data.outliers.size(), crossed, data.outliers_test))
      rows.legend.push_back(std::move(row));
  }
  std::vector<detail::RegionToDraw> regions;
  for (const detail::Average& a : rows.drawn)
    if (const MethodResult* m = data.result(a.id); m && m->confidence)
      regions.push_back({a.id, a.rotation, *m->confidence});
  const double width = data.bounds()[1] - data.bounds()[0];
  double marker = 0.045 * width / 2;
  // Where regions are drawn the markers fit inside the smallest (down to a
  // dot), so that zooming in shows each region around its average.
  for (const detail::RegionToDraw& r : regions)
    marker = std::min(marker, std::max(0.002 * width, 0.4 * r.region.semi_axes(2)));
  if (!regions.empty())
    add(std::make_unique<detail::ConfidenceRegions>(regions, data.line_half_length()));
  add(std::make_unique<detail::Averages>(rows.drawn, data.line_half_length(), marker));
  const detail::Legend* key = nullptr;
  if (legend && !rows.legend.empty()) key = add(std::make_unique<detail::Legend>(rows.legend));
  if (legend && colours.lut)
    add(std::make_unique<detail::ColorBar>(colours.lut, colours.title, colours.ticks, key));
  if (options.show_note && n > 0)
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
  detail::place_camera(renderer, data, results_text, metrics);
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
  auto b = data.bounds();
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

}  // namespace rotavg::render
