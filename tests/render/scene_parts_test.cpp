// The figure's parts (scene_part.hpp): what each hands to the vector overlay
// is what it draws in the raster, and hiding the raster for export hides its
// shapes but leaves its text (GL2PS exports text itself).
#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkMapper.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>

#include <functional>
#include <memory>

#include "box_axes.hpp"
#include "figure_keys.hpp"
#include "rotavg/core/angles.hpp"
#include "scene_actors.hpp"
#include "text_lines.hpp"
#include "world_parts.hpp"

namespace rotavg::render::detail {
namespace {

struct View {
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  View() {
    window->SetSize(1600, 1200);  // a unit of 1200: lines 3 px, points scaled by 4/3
    window->AddRenderer(renderer);
    auto* c = renderer->GetActiveCamera();
    c->SetPosition(20, 20, 15);
    c->SetViewUp(0, 0, 1);
    renderer->ResetCamera(-4, 4, -4, 4, -4, 4);
  }
};

std::size_t visible_shapes(const ScenePart& part) {
  std::size_t n = 0;
  for (vtkProp* p : part.props()) n += p->GetVisibility() && !vtkTextActor::SafeDownCast(p);
  return n;
}

std::size_t visible_texts(const ScenePart& part) {
  std::size_t n = 0;
  for (vtkProp* p : part.props()) n += p->GetVisibility() && vtkTextActor::SafeDownCast(p);
  return n;
}

std::vector<Average> two_averages() {
  return {{"rva", quat_from_rotvec(Vec3(0.3, 0.2, 0.1)), 1}, {"qaa", Quat::Identity(), 2}};
}

TEST(ScenePart, EveryPartHidesItsShapesButNotItsTextForExport) {
  View view;
  const std::vector<Vec3> points = {Vec3(0.1, 0.2, 0.3), Vec3(-1, 0, 0)};
  const auto geometry = make_cloud_geometry(points);
  std::vector<std::function<std::unique_ptr<ScenePart>()>> makers = {
      [] { return std::make_unique<Ball>(kPi); },
      [] { return std::make_unique<BoxAxes>(kPi, true, true); },
      [&] {
        return std::make_unique<Cloud>(geometry, std::make_shared<std::vector<Vec3>>(points),
                                       std::vector<double>{}, nullptr, 4.0);
      },
      [] { return std::make_unique<Averages>(two_averages(), 2.0, 0.2); },
      [] {
        return std::make_unique<Legend>(std::vector<LegendEntry>{{"rva", {1, 0, 0}}});
      },
      [] {
        return std::make_unique<ColorBar>(make_colormap(0, 1), "angle (°)",
                                          std::vector<double>{0, 0.5, 1});
      },
      [] { return std::make_unique<TextLines>("two\nlines", 0.01, 0.9, true, 0.02); },
  };
  const auto metrics = FrameMetrics::of(view.renderer);
  for (std::size_t i = 0; i < makers.size(); ++i) {
    const auto part = makers[i]();
    part->layout(view.renderer, metrics);
    part->set_raster_visible(true);
    const std::size_t texts = visible_texts(*part);
    part->set_raster_visible(false);
    EXPECT_EQ(visible_shapes(*part), 0u) << "part " << i;
    EXPECT_EQ(visible_texts(*part), texts) << "part " << i;
    for (vtkProp* p : part->props()) {
      if (auto* t = vtkTextActor::SafeDownCast(p)) {  // no backdrop over exported text
        EXPECT_EQ(t->GetTextProperty()->GetBackgroundOpacity(), 0.0) << "part " << i;
      }
    }
    part->set_raster_visible(true);
    EXPECT_GT(visible_shapes(*part) + visible_texts(*part), 0u) << "part " << i;
  }
}

TEST(ScenePart, TheBallsVectorsAreItsCirclesAtItsLineWidth) {
  View view;
  Ball ball(kPi);
  ball.layout(view.renderer, FrameMetrics::of(view.renderer));
  VectorGeometry out;
  ball.add_vector_geometry(out);
  auto* actor = vtkActor::SafeDownCast(ball.props()[0]);
  auto* data = vtkPolyData::SafeDownCast(actor->GetMapper()->GetInput());
  EXPECT_EQ(out.lines.size(), std::size_t(data->GetNumberOfPoints() - data->GetNumberOfLines()));
  for (const auto& l : out.lines) {
    EXPECT_NEAR(l.a.norm(), kPi, 1e-6);  // float points
    EXPECT_EQ(l.width_px, actor->GetProperty()->GetLineWidth());
  }
}

TEST(ScenePart, AveragesExportAMarkerEachAndTheLinesTheyDraw) {
  View view;
  Averages averages(two_averages(), 2.0, 0.2);
  EXPECT_EQ(averages.props().size(), 3u);  // two markers; the identity has no axis line
  averages.layout(view.renderer, FrameMetrics::of(view.renderer));
  VectorGeometry out;
  averages.add_vector_geometry(out);
  ASSERT_EQ(out.dots.size(), 2u);
  EXPECT_TRUE(out.dots[0].outline);
  EXPECT_DOUBLE_EQ(out.dots[0].radius_world, 0.1);
  EXPECT_TRUE(out.dots[0].at.isApprox(Vec3(0.3, 0.2, 0.1)));
  ASSERT_EQ(out.lines.size(), 24u);
  auto* line = vtkActor::SafeDownCast(averages.props()[1]);
  for (const auto& l : out.lines) {
    EXPECT_EQ(l.width_px, line->GetProperty()->GetLineWidth());
    EXPECT_LE(l.a.norm(), 2.0 + 1e-12);
  }
}

TEST(ScenePart, CloudExportsADotAPointInItsColours) {
  View view;
  const std::vector<Vec3> points = {Vec3(0.1, 0.2, 0.3), Vec3(-1, 0, 0)};
  const auto lut = make_colormap(0, 1);
  Cloud cloud(make_cloud_geometry(points), std::make_shared<std::vector<Vec3>>(points), {0, 1}, lut,
              6.0);
  const auto metrics = FrameMetrics::of(view.renderer);
  cloud.layout(view.renderer, metrics);
  VectorGeometry out;
  cloud.add_vector_geometry(out);
  ASSERT_EQ(out.dots.size(), 2u);
  Rgb hi;
  lut->GetColor(1, &hi.r);
  EXPECT_EQ(out.dots[1].color.g, hi.g);
  EXPECT_DOUBLE_EQ(out.dots[0].radius_px, 3.0 * metrics.point_scale);
  EXPECT_DOUBLE_EQ(cloud.actor()->GetProperty()->GetPointSize(), 6.0 * metrics.point_scale);
}

TEST(ScenePart, KeysAndAxesExportWhatTheyLaidOut) {
  View view;
  const auto metrics = FrameMetrics::of(view.renderer);
  Legend legend({{"rva", {1, 0, 0}}, {"qaa", {0, 1, 0}}});
  legend.layout(view.renderer, metrics);
  ColorBar bar(make_colormap(0, 1), "angle (°)", {0, 0.5, 1});
  bar.layout(view.renderer, metrics);
  VectorGeometry keys;
  legend.add_vector_geometry(keys);
  bar.add_vector_geometry(keys);
  EXPECT_EQ(keys.rects.size(), legend.shapes().rects().size() + bar.shapes().rects().size());
  EXPECT_EQ(keys.rects[1].fill.r, 1.0);  // the first swatch

  BoxAxes axes(kPi, true, true);
  axes.layout(view.renderer, metrics);
  VectorGeometry box;
  axes.add_vector_geometry(box);
  ASSERT_EQ(box.axes.size(), axes.segments().size());
  for (std::size_t i = 0; i < box.axes.size(); ++i) {
    EXPECT_EQ(box.axes[i].behind, axes.segments()[i].grid);
    EXPECT_EQ(box.axes[i].width_px, axes.segments()[i].grid ? 1.0 : 0.5 * metrics.line_px);
  }
}

}  // namespace
}  // namespace rotavg::render::detail
