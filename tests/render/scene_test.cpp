// Scene API: colours, option parsing, views and camera (checked in rendered
// pixels), picking, bad arguments, and that snapshots leave the scene alone.
#include "rotavg/render/scene.hpp"

#include <gtest/gtest.h>
#include <vtkActor.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkPropCollection.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>

#include <cstdlib>
#include <set>

#include "rotavg/core/methods.hpp"
#include "rotavg/render/offscreen_context.hpp"
#include "rotavg/render/snapshot.hpp"

namespace rotavg::render {
namespace {

double distance(Rgb a, Rgb b) {
  return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b);
}

TEST(MethodColor, OneDistinctFixedColourPerMethod) {
  const auto& catalog = method_catalog();
  ASSERT_EQ(catalog.size(), 9u);
  for (std::size_t i = 0; i < catalog.size(); ++i)
    for (std::size_t j = i + 1; j < catalog.size(); ++j)
      EXPECT_GT(distance(method_color(catalog[i].id), method_color(catalog[j].id)), 0.25)
          << catalog[i].id << " vs " << catalog[j].id;
  EXPECT_EQ(distance(method_color("ri-rv"), method_color("ri-rv")), 0.0);
  for (const auto& m : catalog)  // none may be the unknown-id grey or the plain cloud
    EXPECT_GT(distance(method_color(m.id), method_color("no-such-method")), 0.2) << m.id;
}

TEST(ParseColorBy, AcceptsTheFourForms) {
  std::string id;
  EXPECT_EQ(parse_color_by("angle", &id), ColorBy::angle);
  EXPECT_EQ(parse_color_by("index", &id), ColorBy::index);
  EXPECT_EQ(parse_color_by("none", &id), ColorBy::none);
  EXPECT_EQ(parse_color_by("residual:ri-l1", &id), ColorBy::residual);
  EXPECT_EQ(id, "ri-l1");
  EXPECT_THROW(parse_color_by("residual:nope", &id), std::invalid_argument);
  EXPECT_THROW(parse_color_by("colour", &id), std::invalid_argument);
}

TEST(Scene, RejectsBadViewsCamerasAndOptions) {
  Scene scene;
  EXPECT_EQ(view_names().size(), 7u);
  for (const auto& v : view_names()) EXPECT_NO_THROW(scene.apply_view(v));
  EXPECT_THROW(scene.apply_view("top"), std::invalid_argument);
  EXPECT_THROW(scene.set_camera(Vec3(1, 1, 1), Vec3(1, 1, 1), Vec3(0, 0, 1)),
               std::invalid_argument);
  EXPECT_THROW(scene.set_camera(Vec3(0, 0, 5), Vec3(0, 0, 0), Vec3(0, 0, 1)),
               std::invalid_argument);
  SceneOptions bad;
  bad.point_size = 0;
  EXPECT_THROW(scene.set_options(bad), std::invalid_argument);
  EXPECT_THROW(render_image(scene, 0, 10), std::invalid_argument);
  EXPECT_THROW(render_image(scene, 10, max_snapshot_size + 1), std::invalid_argument);
}

// A scene of samples at the given rotation vectors only, plain colour.
Scene& bare(Scene& scene, const std::vector<Vec3>& points) {
  RotationSet set;
  for (const auto& p : points) set.rotations.push_back(quat_from_rotvec(p));
  SceneOptions o;
  o.color_by = ColorBy::none;
  o.point_size = 12;
  o.show_ball = o.show_axes = o.show_grid = o.show_legend = o.show_note = false;
  scene.set_data(set, {});
  scene.set_options(o);
  return scene;
}

// Mean column of the cloud's pixels, as a fraction of the width (-1: none).
double cloud_x(const Image& im) {
  const Rgb c = cloud_color();
  double sum = 0;
  std::size_t n = 0;
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      const unsigned char* p = &im.rgb[(std::size_t(y) * im.width + x) * 3];
      if (std::abs(p[0] - 255 * c.r) + std::abs(p[1] - 255 * c.g) + std::abs(p[2] - 255 * c.b) <
          120) {
        sum += x;
        ++n;
      }
    }
  return n ? sum / n / im.width : -1;
}

TEST(Scene, NamedViewsLookAlongTheirAxis) {
  Scene scene;
  bare(scene, {Vec3(2, 0, 0), Vec3(1.9, 0.05, 0)});
  scene.apply_view("+z");  // x to the right, y up
  EXPECT_GT(cloud_x(render_image(scene, 200, 150)), 0.6);
  scene.apply_view("-z");  // seen from below: x to the left
  const double left = cloud_x(render_image(scene, 200, 150));
  EXPECT_GE(left, 0.0);
  EXPECT_LT(left, 0.4);
  scene.apply_view("+y");  // from +y, z up: x points left
  EXPECT_LT(cloud_x(render_image(scene, 200, 150)), 0.4);
  scene.apply_view("-y");
  EXPECT_GT(cloud_x(render_image(scene, 200, 150)), 0.6);
}

TEST(Scene, ExplicitCameraIsUsed) {
  Scene scene;
  bare(scene, {Vec3(2, 0, 0)});
  scene.set_camera(Vec3(0, 0, 12), Vec3(0, 0, 0), Vec3(0, 1, 0));
  EXPECT_GT(cloud_x(render_image(scene, 200, 150)), 0.6);
  scene.set_camera(Vec3(0, 0, 12), Vec3(0, 0, 0), Vec3(0, -1, 0));  // upside down
  EXPECT_LT(cloud_x(render_image(scene, 200, 150)), 0.4);
}

TEST(Scene, AutomaticCameraKeepsFarAxisLinesInView) {
  // A long axis line (axis_length 3 x the cloud) must fit in every view.
  RotationSet set;
  set.rotations = {quat_from_rotvec(Vec3(0.5, 0.5, 0.5)), quat_from_rotvec(Vec3(0.6, 0.4, 0.5))};
  const auto results = average_all({"rva"}, set);
  SceneOptions o;
  o.methods = {"rva"};
  o.axis_length = 3;
  o.show_ball = o.show_axes = o.show_grid = o.show_legend = o.show_note = false;
  Scene scene;
  scene.set_data(set, results);
  scene.set_options(o);
  const Rgb c = method_color("rva");
  for (const auto& view : view_names()) {
    if (view == "+z" || view == "-z") continue;  // nearly end-on there
    scene.apply_view(view);
    const Image im = render_image(scene, 160, 120);
    int min_x = im.width, max_x = -1;
    for (int y = 0; y < im.height; ++y)
      for (int x = 0; x < im.width; ++x) {
        const unsigned char* p = &im.rgb[(std::size_t(y) * im.width + x) * 3];
        if (std::abs(p[0] - 255 * c.r) < 4 && std::abs(p[1] - 255 * c.g) < 4 &&
            std::abs(p[2] - 255 * c.b) < 4) {
          min_x = std::min(min_x, x);
          max_x = std::max(max_x, x);
        }
      }
    ASSERT_GE(max_x, 0) << view << ": line not drawn";
    EXPECT_GT(min_x, 0) << view << ": line clipped at the left";
    EXPECT_LT(max_x, im.width - 1) << view << ": line clipped at the right";
    EXPECT_GT(max_x - min_x, im.width / 6) << view << ": line too short to read";
  }
}

TEST(Scene, PickSampleFindsThePointUnderTheCursor) {
  Scene scene;
  bare(scene, {Vec3(2, 0, 0), Vec3(-2, 0, 0), Vec3(0, 2, 0)});
  scene.apply_view("+z");
  const auto factory = offscreen_context_factory();
  ASSERT_NE(factory, nullptr);
  auto context = factory(300, 200);
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  window->SetOwnContext(false);
  window->SetIsCurrent(true);
  window->SetReadyForRendering(true);
  window->SetSize(300, 200);
  ASSERT_TRUE(window->InitializeFromCurrentContext());
  scene.add_to(window);
  window->Render();
  for (std::size_t i = 0; i < 3; ++i) {
    const Vec3 p = i == 0 ? Vec3(2, 0, 0) : i == 1 ? Vec3(-2, 0, 0) : Vec3(0, 2, 0);
    scene.renderer()->SetWorldPoint(p.x(), p.y(), p.z(), 1.0);
    scene.renderer()->WorldToDisplay();
    const double* d = scene.renderer()->GetDisplayPoint();
    const auto picked = scene.pick_sample(int(d[0] + 0.5), int(d[1] + 0.5));
    ASSERT_TRUE(picked.has_value()) << "sample " << i;
    EXPECT_EQ(*picked, i);
  }
  EXPECT_FALSE(scene.pick_sample(3, 3).has_value());  // a corner: nothing there
  scene.remove_from(window);
  window->Finalize();
}

TEST(Scene, RebuildKeepsPropsAddedByOthers) {
  Scene scene;
  bare(scene, {Vec3(1, 0, 0)});
  auto context = offscreen_context_factory()(64, 48);
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  window->SetOwnContext(false);
  window->SetIsCurrent(true);
  window->SetReadyForRendering(true);
  window->SetSize(64, 48);
  ASSERT_TRUE(window->InitializeFromCurrentContext());
  scene.add_to(window);
  vtkNew<vtkActor> highlight;  // as the GUI might add for a picked sample
  scene.renderer()->AddActor(highlight);
  window->Render();
  const int built = scene.renderer()->GetViewProps()->GetNumberOfItems();
  EXPECT_GT(built, 1);
  SceneOptions o = scene.options();
  o.point_size = 3;
  scene.set_options(o);
  window->Render();  // rebuilds
  EXPECT_TRUE(scene.renderer()->GetViewProps()->IsItemPresent(highlight));
  EXPECT_EQ(scene.renderer()->GetViewProps()->GetNumberOfItems(), built);
  scene.remove_from(window);
  window->Finalize();
}

TEST(Scene, WindowMayOutliveTheScene) {
  auto context = offscreen_context_factory()(64, 48);
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  window->SetOwnContext(false);
  window->SetIsCurrent(true);
  window->SetReadyForRendering(true);
  window->SetSize(64, 48);
  ASSERT_TRUE(window->InitializeFromCurrentContext());
  {
    Scene scene;
    bare(scene, {Vec3(1, 0, 0)});
    scene.add_to(window);
    window->Render();
  }
  window->Render();  // the renderer lives on in the window; no callback into the dead scene
  EXPECT_EQ(window->GetRenderers()->GetNumberOfItems(), 2);  // the scene and its front layer
  window->Finalize();
}

TEST(Scene, SnapshotsDoNotTouchTheScenesRenderer) {
  Scene scene;
  bare(scene, {Vec3(1, 0, 0)});
  render_image(scene, 50, 40);
  EXPECT_EQ(scene.renderer()->GetRenderWindow(), nullptr);
  EXPECT_EQ(scene.renderer()->GetActors()->GetNumberOfItems(), 0);  // built lazily, in clones
}

TEST(Scene, EmptySceneRenders) {
  Scene scene;
  const Image im = render_image(scene, 120, 90);
  EXPECT_EQ(im.rgb.size(), 120u * 90 * 3);
}

TEST(Backend, X11WithoutDisplayIsAClearError) {
  const char* saved = std::getenv("DISPLAY");
  const std::string keep = saved ? saved : "";
  unsetenv("DISPLAY");
  Scene scene;
  try {
    render_image(scene, 20, 20, Backend::x11);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("DISPLAY"), std::string::npos) << e.what();
  }
  if (saved) setenv("DISPLAY", keep.c_str(), 1);
  EXPECT_EQ(parse_backend("x11"), Backend::x11);
  EXPECT_THROW(parse_backend("egl"), std::invalid_argument);
  EXPECT_THROW(parse_figure_format("jpg"), std::invalid_argument);
}

}  // namespace
}  // namespace rotavg::render
