// The axes box: tick values and labels, and its layout for a camera (which
// edge carries the labels, where the grid goes).
#include "box_axes.hpp"

#include <gtest/gtest.h>
#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <cmath>

#include "rotavg/core/angles.hpp"

namespace rotavg::render::detail {
namespace {

TEST(AxisTicks, NiceStepsAtMostSeven) {
  EXPECT_EQ(axis_ticks(kPi), (std::vector<double>{-3, -2, -1, 0, 1, 2, 3}));
  const auto small = axis_ticks(0.8);  // 0.2 would give nine
  ASSERT_EQ(small.size(), 7u);
  EXPECT_DOUBLE_EQ(small.front(), -0.75);
  EXPECT_DOUBLE_EQ(small[1] - small[0], 0.25);
  for (double half : {0.013, 0.5, 1.0, 2.2, 7.0, 40.0}) {
    const auto t = axis_ticks(half);
    EXPECT_LE(t.size(), 7u) << half;
    EXPECT_GE(t.size(), 3u) << half;
    EXPECT_LE(t.back(), half * (1 + 1e-9)) << half;
    EXPECT_DOUBLE_EQ(t.front(), -t.back()) << half;
  }
}

TEST(AxisTicks, LabelsHaveTheDecimalsOfTheStep) {
  EXPECT_EQ(tick_label(-3, 1), "-3");
  EXPECT_EQ(tick_label(0.5, 0.5), "0.5");
  EXPECT_EQ(tick_label(-0.25, 0.25), "-0.25");
  EXPECT_EQ(tick_label(-1e-17, 0.25), "0.00");  // no "-0"
}

// A renderer of a given size looking at the box from `eye`.
struct View {
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  View(const Vec3& eye, const Vec3& up, bool parallel) {
    window->SetSize(800, 600);
    window->AddRenderer(renderer);
    auto* c = renderer->GetActiveCamera();
    c->SetFocalPoint(0, 0, 0);
    c->SetPosition(eye.data());
    c->SetViewUp(up.data());
    c->SetParallelProjection(parallel);
    renderer->ResetCamera(-4, 4, -4, 4, -4, 4);
  }
};

// Edges (not grid, not ticks) of the box, as the axis each runs along and
// the fixed coordinates of the other two.
std::vector<std::pair<int, Vec3>> labelled_edges(const BoxAxes& axes, double h) {
  std::vector<std::pair<int, Vec3>> out;
  for (const auto& s : axes.segments()) {
    if (s.grid) continue;
    const Vec3 d = s.b - s.a;
    for (int a = 0; a < 3; ++a)
      if (std::abs(d[a] - 2 * h) < 1e-9) out.push_back({a, s.a});
  }
  return out;
}

TEST(BoxAxes, IsoViewLabelsTheLowerAndLeftOuterEdges) {
  const double h = kPi;
  BoxAxes axes(h, true, true);
  View view(Vec3(20, 20, 15), Vec3(0, 0, 1), false);
  axes.layout(view.renderer, FrameMetrics::of(view.renderer));
  const auto edges = labelled_edges(axes, h);
  ASSERT_EQ(edges.size(), 3u);  // one per axis
  for (const auto& [axis, at] : edges) {
    if (axis == 2) {  // z runs up the screen: labels on the left, the -x, +y edge
      EXPECT_DOUBLE_EQ(at.x(), h);
      EXPECT_DOUBLE_EQ(at.y(), -h);
    } else {  // x and y: the bottom edges, z = -h, on the camera's side
      EXPECT_DOUBLE_EQ(at.z(), -h);
      EXPECT_DOUBLE_EQ(at[1 - axis], h);
    }
  }
  // The grid lies on the three faces turned away: x = -h, y = -h, z = -h.
  std::size_t grid = 0;
  for (const auto& s : axes.segments())
    if (s.grid) {
      ++grid;
      const bool on_far_face = (std::abs(s.a.x() + h) < 1e-9 && std::abs(s.b.x() + h) < 1e-9) ||
                               (std::abs(s.a.y() + h) < 1e-9 && std::abs(s.b.y() + h) < 1e-9) ||
                               (std::abs(s.a.z() + h) < 1e-9 && std::abs(s.b.z() + h) < 1e-9);
      EXPECT_TRUE(on_far_face) << s.a.transpose() << " -> " << s.b.transpose();
    }
  EXPECT_GT(grid, 30u);
}

TEST(BoxAxes, AxisViewHidesTheAxisSeenEndOnAndGridsOnlyTheBackFace) {
  const double h = 1.0;
  BoxAxes axes(h, true, true);
  View view(Vec3(0, 0, 20), Vec3(0, 1, 0), true);  // +z view
  axes.layout(view.renderer, FrameMetrics::of(view.renderer));
  for (const auto& [axis, at] : labelled_edges(axes, h)) EXPECT_NE(axis, 2);
  EXPECT_EQ(labelled_edges(axes, h).size(), 2u);
  for (const auto& s : axes.segments())
    if (s.grid) {
      EXPECT_DOUBLE_EQ(s.a.z(), -h);
      EXPECT_DOUBLE_EQ(s.b.z(), -h);
    }
  std::size_t shown = 0;
  for (vtkProp* p : axes.props()) shown += p->GetVisibility() && vtkTextActor::SafeDownCast(p);
  EXPECT_EQ(shown, 2 * (axis_ticks(h).size() + 1));  // x and y: ticks and a title each
}

TEST(BoxAxes, GridOnlyAndLabelsOnly) {
  View view(Vec3(20, 20, 15), Vec3(0, 0, 1), false);
  BoxAxes grid_only(2.0, false, true);
  grid_only.layout(view.renderer, FrameMetrics::of(view.renderer));
  for (const auto& s : grid_only.segments()) EXPECT_TRUE(s.grid);
  EXPECT_FALSE(grid_only.segments().empty());
  BoxAxes labels_only(2.0, true, false);
  labels_only.layout(view.renderer, FrameMetrics::of(view.renderer));
  for (const auto& s : labels_only.segments()) EXPECT_FALSE(s.grid);
  EXPECT_EQ(labelled_edges(labels_only, 2.0).size(), 3u);
}

TEST(BoxAxes, NoGridLineDoublesALabelledEdge) {
  const double h = 1.0;  // ticks reach +-1: grid lines at the face borders
  BoxAxes axes(h, true, true);
  View view(Vec3(20, 20, 15), Vec3(0, 0, 1), false);
  axes.layout(view.renderer, FrameMetrics::of(view.renderer));
  for (const auto& e : axes.segments()) {
    if (e.grid) continue;
    for (const auto& g : axes.segments())
      if (g.grid) {
        const bool same = ((g.a - e.a).norm() < 1e-9 && (g.b - e.b).norm() < 1e-9) ||
                          ((g.a - e.b).norm() < 1e-9 && (g.b - e.a).norm() < 1e-9);
        EXPECT_FALSE(same) << e.a.transpose() << " -> " << e.b.transpose();
      }
  }
}

}  // namespace
}  // namespace rotavg::render::detail
