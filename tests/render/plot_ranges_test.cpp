// What the plot's axes show: a constant computed with rounding noise is the
// constant (short labels), a series far from 0 is drawn, long labels get room,
// and gaps in time are not bridged by a line (issue 27).
#include <gtest/gtest.h>

#include <cmath>

#include "plot_gaps.hpp"
#include "plot_layout.hpp"
#include "plot_ticks.hpp"
#include "rotavg/render/plot.hpp"

namespace rotavg::render {
namespace {

// Pixels of the series' colour (Okabe-Ito blue) in columns [c0, c1).
int blue_pixels(const Image& im, int c0 = 0, int c1 = -1) {
  if (c1 < 0) c1 = im.width;
  int n = 0;
  for (int row = 0; row < im.height; ++row)
    for (int col = c0; col < c1; ++col) {
      const unsigned char* p = &im.rgb[(std::size_t(row) * im.width + col) * 3];
      n += p[0] < 60 && p[1] > 80 && p[1] < 150 && p[2] > 140;
    }
  return n;
}

PlotOptions small() {
  PlotOptions o;
  o.width = 800;
  o.height = 500;
  return o;
}

TEST(PlotRanges, AConstantWithRoundingNoiseIsDrawnAsTheConstant) {
  std::vector<double> y;
  for (int i = 0; i < 50; ++i) y.push_back(23.40184 + (i % 3) * 3.6e-15);
  const detail::DataRange d = detail::finite_range(y);
  EXPECT_NEAR(d.range.max - d.range.min, 1.0, 1e-12);
  const detail::Ticks t = detail::round_ticks(d.range, 400, 13, false, false);
  ASSERT_GE(t.labels.size(), 2u);
  for (const std::string& label : t.labels) EXPECT_LE(label.size(), 5u) << label;
  // A real variation, however small against the values, is still shown.
  const detail::DataRange v = detail::finite_range({100.0, 100.0 + 1e-3});
  EXPECT_NEAR(v.range.max - v.range.min, 1e-2, 1e-6);  // 1e-4 of the values' size
  const detail::DataRange w = detail::finite_range({100.0, 101.0});
  EXPECT_EQ(w.range.min, 100.0);
  EXPECT_EQ(w.range.max, 101.0);
}

TEST(PlotRanges, ASeriesFarFromZeroAgainstItsSpanIsDrawn) {
  PlotSeries s;
  for (int i = 0; i < 40; ++i) {
    s.x.push_back(i);
    s.y.push_back(100 + 0.01 * i);  // VTK's chart drew none of this unshifted
  }
  s.x_label = "sample index";
  s.y_label = "angle (°)";
  EXPECT_GT(blue_pixels(render_plot(s, small())), 400);
}

TEST(PlotRanges, LongTickLabelsWidenTheLeftMarginOnly) {
  const detail::PlotLayout base = detail::plot_layout(800, 500, true);
  detail::PlotLayout l = base;
  detail::fit_left_labels(l, 5, 800);  // "-0.75": the margin holds it already
  EXPECT_EQ(l.left, base.left);
  detail::fit_left_labels(l, 10, 800);
  EXPECT_GT(l.left, base.left + 30);
  EXPECT_EQ(l.left + l.width, base.left + base.width);  // the right edge stays
  detail::fit_left_labels(l, 400, 800);
  EXPECT_LE(l.left, 800 / 3);
}

// Two runs of samples in time with nothing between 1 s and 3 s.
PlotSeries gapped(int per_run) {
  PlotSeries s;
  for (const double start : {0.0, 3.0})
    for (int i = 0; i < per_run; ++i) {
      s.x.push_back(start + double(i) / per_run);
      s.y.push_back(5 + std::sin(i * 0.05));
    }
  s.x_label = "time (s)";
  s.y_label = "angle (°)";
  return s;
}

TEST(PlotRanges, GapsInTimeAreNotBridged) {
  EXPECT_NEAR(detail::joined_step(gapped(100).x), 0.03, 1e-12);
  EXPECT_TRUE(std::isinf(detail::joined_step({0, 1})));
  for (const int per_run : {100, 20000}) {  // a line with markers; the envelope
    const Image im = render_plot(gapped(per_run), small());
    // x from 0 to 4 s: 1.5 s to 2.5 s is well inside the gap.
    const detail::PlotLayout l = detail::plot_layout(800, 500, false);
    const int c0 = l.left + int(l.width * 1.6 / 4), c1 = l.left + int(l.width * 2.4 / 4);
    EXPECT_EQ(blue_pixels(im, c0, c1), 0) << per_run << " samples per run";
    EXPECT_GT(blue_pixels(im, l.left, c0), 100) << per_run;
  }
}

}  // namespace
}  // namespace rotavg::render
