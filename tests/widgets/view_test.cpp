// The view is not blank and shows the cloud at the device pixel ratio the
// test runs with (1, or 2 and 1.5 under QT_SCALE_FACTOR in further ctest entries),
// and survives hide/show and resize.
#include <gtest/gtest.h>

#include <QTest>
#include <cmath>

#include "gui_test_util.hpp"
#include "rotavg/widgets/display_panel.hpp"
#include "rotavg/widgets/scene_view.hpp"

using namespace rotavg;

namespace {
double expected_dpr() {
  const QByteArray v = qgetenv("ROTAVG_EXPECT_DPR");
  return v.isEmpty() ? 1.0 : v.toDouble();
}

void check_frame(widgets::MainWindow& w, const char* when) {
  widgets::SceneView* view = test::view(w);
  const QImage img = view->grabFramebuffer();
  const double dpr = expected_dpr();
  EXPECT_EQ(img.width(), int(std::lround(view->width() * dpr))) << when;
  EXPECT_EQ(img.height(), int(std::lround(view->height() * dpr))) << when;
  // Something drawn, and the cloud's own colour among it.
  EXPECT_GT(test::count_non_background(img), img.width() * img.height() / 100) << when;
  EXPECT_GT(test::count_color(img, render::cloud_color(), 10), 200) << when;
}
}  // namespace

TEST(View, NotBlankAndShowsTheCloud) {
  auto w = test::make_window();
  EXPECT_DOUBLE_EQ(test::view(*w)->devicePixelRatioF(), expected_dpr());
  ASSERT_TRUE(test::open_and_wait(*w, test::data_file("pendulum.csv")));
  render::SceneOptions o;
  test::display_panel(*w)->apply_to(o);
  o.color_by = render::ColorBy::none;  // the cloud in its one colour
  o.point_size = 6;
  test::display_panel(*w)->set_from(o);
  ASSERT_TRUE(test::frame_after(*w, [&] { emit test::display_panel(*w)->changed(); }));
  check_frame(*w, "first show");

  const QSize before = test::view(*w)->size();
  ASSERT_TRUE(test::frame_after(*w, [&] { w->resize(w->width() - 150, w->height() - 120); }));
  ASSERT_NE(test::view(*w)->size(), before);
  check_frame(*w, "after resize");

  test::view(*w)->hide();
  QTest::qWait(50);
  ASSERT_TRUE(test::frame_after(*w, [&] { test::view(*w)->show(); }));
  check_frame(*w, "after hide and show");
}
