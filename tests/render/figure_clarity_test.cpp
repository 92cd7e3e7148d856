// What keeps the averages readable (issue 10): they are drawn over a dense
// cloud; coinciding lines share their length in dashes and the legend says so;
// axis labels leave the keys and the note clear; the note can be hidden.
#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkMapper.h>
#include <vtkPolyData.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextActor.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>

#include "box_axes.hpp"
#include "pixels_of.hpp"
#include "rotavg/core/methods.hpp"
#include "rotavg/render/snapshot.hpp"
#include "scene_actors.hpp"
#include "test_support/read_file.hpp"
#include "world_parts.hpp"

namespace rotavg::render {
namespace {

using testing::pixels_of;

MethodResult result(const std::string& id, const Quat& q) {
  MethodResult r;
  r.id = id;
  r.status = Status::ok;
  r.rotation = q;
  return r;
}

// 20000 big points in a ball of radius 0.2 around the origin hide whatever is
// drawn inside it by depth; the front layer shows the marker and line anyway:
// the figure with the average differs from the one without in many pixels.
TEST(FigureClarity, AveragesAreDrawnOverADenseCloud) {
  std::mt19937_64 rng(10);
  std::normal_distribution<double> g(0.0, 0.08);
  RotationSet set;
  for (int i = 0; i < 20000; ++i)
    set.rotations.push_back(quat_from_rotvec(Vec3(g(rng), g(rng), g(rng))));
  SceneOptions o;
  o.methods = {"qaa"};
  o.color_by = ColorBy::none;
  o.point_size = 10;
  o.show_legend = o.show_note = o.show_axes = o.show_grid = false;
  o.title = "";
  o.show_ball = false;  // the view frames the cloud
  o.axis_length = 0.5;  // the line ends inside the cloud
  auto render = [&](const std::vector<MethodResult>& results) {
    Scene scene;
    scene.set_data(set, results);
    scene.set_options(o);
    return render_image(scene, 400, 300);
  };
  const Image without = render({});
  const Image with = render({result("qaa", quat_from_rotvec(Vec3(0.01, 0.0, 0.0)))});
  std::size_t differ = 0;
  for (std::size_t i = 0; i < with.rgb.size(); i += 3)
    differ += with.rgb[i] != without.rgb[i] || with.rgb[i + 1] != without.rgb[i + 1] ||
              with.rgb[i + 2] != without.rgb[i + 2];
  EXPECT_GT(differ, 60u);  // 0 when the averages are drawn by depth
  EXPECT_GT(pixels_of(with, method_color("qaa")), 30u);
}

TEST(FigureClarity, CoincidingLinesShareTheirLengthInDashes) {
  EXPECT_EQ(detail::line_pieces(0, 1).size(), 1u);
  for (int share : {2, 3, 7}) {
    double length = 0;
    for (int slot = 0; slot < share; ++slot)
      for (const auto& [a, b] : detail::line_pieces(slot, share)) {
        EXPECT_LT(a, b);
        length += b - a;
      }
    EXPECT_NEAR(length, 2.0, 1e-12) << share;  // together, the whole line, once
  }
  // Single link: 0 ~ 1 ~ 2 chain up, 3 stays alone.
  const std::vector<double> at = {0.0, 0.4, 0.8, 5.0};
  const auto group = detail::groups_within(
      at.size(), 0.5, [&](std::size_t i, std::size_t j) { return std::abs(at[i] - at[j]); });
  EXPECT_EQ(group, (std::vector<int>{0, 0, 0, 1}));
}

std::string export_svg(const Scene& scene, const std::string& name) {
  const std::string dir = std::string(ROTAVG_SNAPSHOT_OUTPUT_DIR) + "/clarity";
  std::filesystem::create_directories(dir);
  export_figure(scene, FigureFormat::svg, 800, 600, dir + "/" + name);
  return rotavg::test_support::read_file(dir + "/" + name);
}

TEST(FigureClarity, TheLegendSaysWhichAveragesCoincide) {
  RotationSet set;
  set.rotations = {quat_from_rotvec(Vec3(0.3, 0, 0)), quat_from_rotvec(Vec3(0.35, 0.01, 0))};
  const Quat a = quat_from_rotvec(Vec3(0.32, 0.0, 0.0));
  Scene scene;
  scene.set_data(set, {result("eu-svd", a), result("eu-pd", a),
                       result("rva", quat_from_rotvec(Vec3(0.33, 0.0, 0.0))),
                       result("ri-l1", quat_from_rotvec(Vec3(0.0, 0.3, 0.0)))});
  SceneOptions o;
  o.methods = {"eu-svd", "eu-pd", "rva", "ri-l1"};
  scene.set_options(o);
  const std::string svg = export_svg(scene, "coincide.svg");
  // eu-svd, eu-pd and rva share an axis (x); ri-l1's is y.
  EXPECT_NE(svg.find("Axes within 0.5\u00b0, dashed in turn:"), std::string::npos);
  EXPECT_NE(svg.find("eu-svd, eu-pd, rva</text>"), std::string::npos) << svg.substr(0, 3000);
  EXPECT_NE(svg.find("Same average within 0.01\u00b0:"), std::string::npos);
  EXPECT_NE(svg.find("eu-svd, eu-pd</text>"), std::string::npos);
}

TEST(FigureClarity, TheNoteIsTypesetAndCanBeHidden) {
  RotationSet set;
  set.rotations = {quat_from_rotvec(Vec3(0.3, 0, 0))};
  Scene scene;
  scene.set_data(set, {});
  SceneOptions o;
  scene.set_options(o);
  EXPECT_NE(export_svg(scene, "note.svg").find("rotation vectors \u03c6 = \u03b8\u00b7axis"),
            std::string::npos);
  o.show_note = false;
  scene.set_options(o);
  EXPECT_EQ(export_svg(scene, "no-note.svg").find("rotation vectors"), std::string::npos);
}

TEST(FigureClarity, AxisLabelsLeaveTheKeysClear) {
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  window->SetSize(800, 600);
  window->SetOffScreenRendering(1);
  window->AddRenderer(renderer);
  renderer->ResetCamera(-4, 4, -4, 4, -4, 4);
  detail::BoxAxes axes(3.0, true, false);
  axes.layout(renderer, detail::FrameMetrics::of_size(800, 600));
  auto visible = [&] {
    std::size_t n = 0;
    for (vtkProp* p : axes.props()) n += vtkTextActor::SafeDownCast(p) && p->GetVisibility();
    return n;
  };
  const std::size_t all = visible();
  ASSERT_GT(all, 10u);
  axes.keep_clear(renderer, {{-1e4, -1e4, -2e4, -2e4}});  // a key off screen: nothing hidden
  EXPECT_EQ(visible(), all);
  axes.keep_clear(renderer, {{0, 300, 800, 600}});  // the upper half
  EXPECT_LT(visible(), all);
  EXPECT_GT(visible(), 0u);
  axes.keep_clear(renderer, {{0, 0, 800, 600}});
  EXPECT_EQ(visible(), 0u);
}

// While the camera moves, a large cloud is drawn thinned (every k-th sample,
// at most kPreviewPoints), and whole again when it stops; a small one always whole.
TEST(FigureClarity, ALargeCloudIsThinnedWhileTheCameraMoves) {
  auto many = std::make_shared<std::vector<Vec3>>();
  for (int i = 0; i < 300000; ++i) many->push_back(Vec3(1e-6 * i, 0.1, 0.2));
  detail::Cloud cloud(detail::make_cloud_geometry(*many), many, {}, nullptr, 4);
  const auto props = cloud.props();
  ASSERT_EQ(props.size(), 2u);
  auto* whole = vtkActor::SafeDownCast(props[0]);
  auto* thin = vtkActor::SafeDownCast(props[1]);
  ASSERT_NE(thin, nullptr);
  EXPECT_LE(vtkPolyData::SafeDownCast(thin->GetMapper()->GetInput())->GetNumberOfPoints(),
            vtkIdType(detail::Cloud::kPreviewPoints));
  EXPECT_TRUE(whole->GetVisibility() && !thin->GetVisibility());
  cloud.set_moving(true);
  EXPECT_TRUE(!whole->GetVisibility() && thin->GetVisibility());
  cloud.set_raster_visible(false);  // an export in the middle of a drag: nothing raster
  EXPECT_TRUE(!whole->GetVisibility() && !thin->GetVisibility());
  cloud.set_raster_visible(true);
  cloud.set_moving(false);
  EXPECT_TRUE(whole->GetVisibility() && !thin->GetVisibility());

  auto few = std::make_shared<std::vector<Vec3>>(many->begin(), many->begin() + 1000);
  detail::Cloud small(detail::make_cloud_geometry(*few), few, {}, nullptr, 4);
  small.set_moving(true);
  ASSERT_EQ(small.props().size(), 1u);
  EXPECT_TRUE(small.props()[0]->GetVisibility());
}

}  // namespace
}  // namespace rotavg::render
