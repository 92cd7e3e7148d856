// The series shared by `rotavg plot` and the window's plot panel
// (sample_series), and the panel's LivePlot: the marker and the band move
// without recomputing the plotted data; screen and data coordinates agree;
// the nearest sample is the one drawn nearest.
#include "rotavg/render/live_plot.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "offscreen_window.hpp"
#include "plot_cases.hpp"
#include "rotavg/core/angles.hpp"
#include "rotavg/core/generators.hpp"
#include "rotavg/core/rotation.hpp"
#include "rotavg/render/sample_series.hpp"

namespace rotavg::render {
namespace {

RotationSet three_about_z() {
  RotationSet set;
  for (const double a : {0.1, -0.2, 0.3})
    set.rotations.push_back(Quat(Eigen::AngleAxisd(a, Vec3::UnitZ())));
  set.times = {0.0, 0.5, 1.0};
  return set;
}

TEST(SampleSeries, AngleAboutAMethodsAxisIsTheTwistAboutIt) {
  const RotationSet set = three_about_z();
  MethodResult m;
  m.id = "ri-rv";
  m.status = Status::ok;
  m.rotation = Quat(Eigen::AngleAxisd(0.5, -Vec3::UnitZ()));  // the axis is -z
  SeriesY y;
  y.kind = SeriesY::Kind::angle_about;
  y.method = &m;
  const PlotSeries s = sample_series(set, SeriesX::time, y);
  EXPECT_EQ(s.x, set.times);
  EXPECT_EQ(s.x_label, "time (s)");
  EXPECT_EQ(s.y_label, "angle about the ri-rv axis (°)");
  EXPECT_NEAR(s.y[0], -0.1 * kDegPerRad, 1e-9);  // about -z
  EXPECT_NEAR(s.y[1], 0.2 * kDegPerRad, 1e-9);
  // Index on x when asked, or when the set has no times.
  EXPECT_EQ(sample_series(set, SeriesX::index, y).x, (std::vector<double>{0, 1, 2}));
  // An axis-only result (hinge-axis) gives its own axis.
  MethodResult hinge;
  hinge.id = "hinge-axis";
  hinge.status = Status::ok;
  hinge.axis_only = Vec3::UnitZ();
  y.method = &hinge;
  EXPECT_NEAR(sample_series(set, SeriesX::time, y).y[2], 0.3 * kDegPerRad, 1e-9);
  // The identity has no axis.
  MethodResult identity = m;
  identity.rotation = Quat::Identity();
  y.method = &identity;
  EXPECT_THROW(sample_series(set, SeriesX::time, y), std::invalid_argument);
}

TEST(SampleSeries, ResidualIsTheSampleTablesResidual) {
  const RotationSet set = three_about_z();
  MethodResult m;
  m.id = "eu-svd";
  m.status = Status::ok;
  m.rotation = Quat::Identity();
  SeriesY y;
  y.kind = SeriesY::Kind::residual;
  y.method = &m;
  const PlotSeries s = sample_series(set, SeriesX::time, y);
  EXPECT_NEAR(s.y[1], 0.2 * kDegPerRad, 1e-9);
  EXPECT_EQ(s.y_label, "distance to the eu-svd average (°)");
  y.method = nullptr;
  EXPECT_THROW(sample_series(set, SeriesX::time, y), std::invalid_argument);
}

TEST(LivePlot, TheMarkerAndTheBandMoveWithoutANewLayout) {
  LivePlot plot;
  plot.set_series(testing::large_series(100000, false), 900, 300, 1);
  EXPECT_EQ(plot.layouts(), 1u);
  for (std::size_t i = 0; i < 1000; i += 7) plot.set_marker(i);
  plot.set_brush(std::make_pair(10.0, 20.0));
  EXPECT_EQ(plot.marker(), 994u);
  EXPECT_EQ(plot.layouts(), 1u);
  plot.set_marker(100000);  // past the series: none
  EXPECT_FALSE(plot.marker());
  plot.resize(1200, 300, 1);
  EXPECT_EQ(plot.layouts(), 2u);
  EXPECT_TRUE(plot.brush());  // kept across a layout
}

TEST(LivePlot, ScreenAndDataCoordinatesAgreeAndTheNearestSampleIsTheOneDrawnThere) {
  LivePlot plot;
  PlotSeries s = testing::small_series();
  plot.set_series(s, 800, 400, 1);
  for (const std::size_t i : {std::size_t(0), std::size_t(5), s.x.size() - 1}) {
    const double dx = plot.display_x(s.x[i]), dy = plot.display_y(s.y[i]);
    EXPECT_NEAR(plot.data_x(dx), s.x[i], 1e-9);
    EXPECT_TRUE(plot.in_plot_area(dx, dy));
    EXPECT_EQ(plot.nearest_sample(dx + 2, dy - 1), i);
  }
  EXPECT_FALSE(plot.in_plot_area(1, 1));  // the margin of the tick labels
  plot.clear();
  EXPECT_FALSE(plot.nearest_sample(100, 100));
  EXPECT_THROW(plot.set_series(PlotSeries{}, 800, 400, 1), std::invalid_argument);
  EXPECT_FALSE(plot.has_series());
}

// Pixels of the selection's magenta (217, 0, 217) in a frame of `plot`.
int magenta_pixels(LivePlot& plot, detail::OffscreenWindow& window, int w, int h) {
  window.window()->Render();
  const Image image = detail::to_image(window.pixels(), w, h);
  int n = 0;
  for (std::size_t i = 0; i + 2 < image.rgb.size(); i += 3)
    n += std::abs(image.rgb[i] - 217) < 40 && image.rgb[i + 1] < 60 &&
         std::abs(image.rgb[i + 2] - 217) < 40;
  (void)plot;
  return n;
}

TEST(LivePlot, TheMarkerIsDrawnOnSmallAndLargeSeries) {
  PlotSeries three;  // test case 3's angles against the index
  three.x = {0, 1, 2};
  three.y = {23, 53, 180};
  three.x_whole = true;
  for (const PlotSeries& s :
       {three, testing::small_series(), testing::large_series(20000, false)}) {
    detail::OffscreenWindow window(800, 400, Backend::osmesa);
    LivePlot plot;
    plot.set_series(s, 800, 400, 1);
    plot.attach(window.window());
    EXPECT_EQ(magenta_pixels(plot, window, 800, 400), 0);
    plot.set_marker(s.x.size() / 2);
    EXPECT_GT(magenta_pixels(plot, window, 800, 400), 100) << s.x.size();
    plot.resize(800, 400, 0.9);  // laid out again: the marker stays
    EXPECT_GT(magenta_pixels(plot, window, 800, 400), 100) << s.x.size();
    // The band tints the brushed range.
    window.window()->Render();
    const Image before = detail::to_image(window.pixels(), 800, 400);
    plot.set_brush(std::make_pair(s.x[0], s.x[s.x.size() / 2 + 1]));
    window.window()->Render();
    const Image after = detail::to_image(window.pixels(), 800, 400);
    int changed = 0;
    for (std::size_t i = 0; i < before.rgb.size(); i += 3)
      changed += before.rgb[i + 2] != after.rgb[i + 2];
    EXPECT_GT(changed, 5000) << s.x.size();
  }
}

}  // namespace
}  // namespace rotavg::render
