// The legend and the colour bar: layout in the window, colours, labels.
#include "figure_keys.hpp"

#include <gtest/gtest.h>
#include <vtkNew.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>

#include "box_axes.hpp"
#include "scene_actors.hpp"

namespace rotavg::render::detail {
namespace {

struct Window {
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  Window(int w, int h) {
    window->SetSize(w, h);
    window->AddRenderer(renderer);
  }
};

TEST(Legend, BoxAtTheTopRightWithOneSwatchPerMethod) {
  const std::vector<LegendEntry> entries = {{"eu-svd (Eq. 4)", {0.0, 0.45, 0.70}},
                                            {"ri-l1 (Hartley et al. 2011)", {0, 0, 0}}};
  Legend legend(entries);
  Window win(800, 600);
  FrameMetrics metrics = FrameMetrics::of(win.renderer);
  ASSERT_EQ(metrics.font_px(0.02), 12);
  legend.layout(win.renderer, metrics);
  const auto& r = legend.shapes().rects();
  ASSERT_EQ(r.size(), 3u);  // box, two swatches
  EXPECT_NEAR(r[0].x1, 0.99 * 800, 1e-9);
  EXPECT_NEAR(r[0].y1, 0.92 * 600, 1e-9);
  EXPECT_LE(r[0].x1 - r[0].x0, 0.3 * 800 + 1e-9);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const auto& s = r[i + 1];
    EXPECT_EQ(s.fill.b, entries[i].color.b);
    EXPECT_GT(s.x0, r[0].x0);  // inside the box
    EXPECT_LT(s.y1, r[0].y1);
    EXPECT_GT(s.y0, r[0].y0);
  }
  EXPECT_GT(r[1].y0, r[2].y1);  // first entry on top
  // Text too large for the window: it shrinks so the box still fits 0.3 of it.
  metrics.unit = 2000;  // 40 px wanted
  legend.layout(win.renderer, metrics);
  EXPECT_LE(legend.shapes().rects()[0].x1 - legend.shapes().rects()[0].x0, 0.3 * 800 + 1e-9);
}

// The window draws text at its device pixel ratio (DPI 72 * ratio: QT_SCALE_FACTOR=2 is DPI
// 144): the legend spaces its lines for the text as drawn, so no two lines overlap and every
// line stays in the box, and the text is at least 9 logical pixels, at any ratio (issue 27).
TEST(Legend, LinesDoNotOverlapAtAnyDevicePixelRatio) {
  const std::vector<LegendEntry> entries = {
      {"eu-svd (Eq. 4)", {0.0, 0.45, 0.70}},
      {"ri-rv (Eq. 22)", {0.8, 0.3, 0.1}},
      {"qaa (Eq. 31)", {0.2, 0.6, 0.2}},
      {"rva and qaa coincide with ri-rv within 0.001 degrees; confidence regions at 0.95 are "
       "drawn about each average",
       {0.3, 0.3, 0.3},
       false}};
  for (const int dpi : {72, 108, 144}) {
    SCOPED_TRACE(dpi);
    const double ratio = dpi / 72.0;
    Legend legend(entries);
    // The view of a 1280x800 window (about 860x640 logical pixels) at this ratio.
    Window win(int(860 * ratio), int(640 * ratio));
    win.window->SetDPI(dpi);
    const FrameMetrics metrics = FrameMetrics::of(win.renderer);
    EXPECT_DOUBLE_EQ(metrics.text_ratio, ratio);
    legend.layout(win.renderer, metrics);
    const ScreenBox box = legend.box();
    std::vector<ScreenBox> lines;
    for (vtkProp* p : legend.props())
      if (auto* t = vtkTextActor::SafeDownCast(p)) lines.push_back(text_box(t, win.renderer));
    ASSERT_GE(lines.size(), 5u);  // the note wraps
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const ScreenBox& l = lines[i];
      EXPECT_GE(l.y1 - l.y0, 0.9 * 9 * ratio) << "line " << i << " is too small to read";
      EXPECT_GE(l.x0, box.x0) << i;
      EXPECT_LE(l.x1, box.x1 + 1) << i;
      EXPECT_GE(l.y0, box.y0 - 1) << i;
      EXPECT_LE(l.y1, box.y1 + 1) << i;
      if (i > 0) {
        EXPECT_LE(l.y1, lines[i - 1].y0 + 1) << "line " << i << " overlaps the one above";
      }
    }
  }
}

TEST(ColorBar, BandsFollowTheColormapAndLabelsAreTheRoundTicks) {
  const std::vector<double> ticks = range_ticks(4.9, 39.6, 6, false);
  EXPECT_EQ(ticks, (std::vector<double>{0, 10, 20, 30, 40}));
  auto lut = make_colormap(ticks.front(), ticks.back());
  ColorBar bar(lut, "angle (°)", ticks);
  Window win(640, 480);
  bar.layout(win.renderer, FrameMetrics::of(win.renderer));
  const auto& bands = bar.shapes().rects();
  ASSERT_EQ(bands.size(), 64u);
  Rgb lo, hi;
  lut->GetColor(0, &lo.r);
  lut->GetColor(40, &hi.r);
  EXPECT_NEAR(bands.front().fill.g, lo.g, 0.05);  // bottom: the low end
  EXPECT_NEAR(bands.back().fill.g, hi.g, 0.05);
  EXPECT_LT(bands.front().y0, bands.back().y0);
  std::vector<std::string> labels;
  for (vtkProp* p : bar.props())
    if (auto* t = vtkTextActor::SafeDownCast(p)) labels.push_back(t->GetInput());
  ASSERT_GE(labels.size(), 6u);  // five values and the title
  EXPECT_EQ(labels[0], "0");
  EXPECT_EQ(labels[2], "20");
  EXPECT_EQ(labels[4], "40");
  EXPECT_EQ(labels[5], "angle (°)");
}

TEST(ColorBar, RangeTicksAreRoundAndCoverTheRange) {
  EXPECT_EQ(range_ticks(0.085, 0.691, 6, false), (std::vector<double>{0, 0.2, 0.4, 0.6, 0.8}));
  EXPECT_EQ(range_ticks(0, 2, 6, true), (std::vector<double>{0, 1, 2}));  // indices: whole steps
  for (const auto& [lo, hi] : std::vector<std::pair<double, double>>{
           {0.001, 36.3}, {17.2, 17.9}, {-3, 1e5}, {1e-7, 3e-7}, {0, 179.9}}) {
    const auto t = range_ticks(lo, hi, 6, false);
    ASSERT_GE(t.size(), 2u);
    EXPECT_LE(t.size(), 6u);
    EXPECT_LE(t.front(), lo + 1e-12 * std::abs(lo));
    EXPECT_GE(t.back(), hi - 1e-12 * std::abs(hi));
  }
}

}  // namespace
}  // namespace rotavg::render::detail
