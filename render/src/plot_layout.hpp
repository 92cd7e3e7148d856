// Where a plot's parts go in a window of a given size, and the data ranges
// its axes show. Internal to rotavg::render.
#pragma once

#include <cstddef>
#include <vector>

namespace rotavg::render::detail {

struct PlotLayout {
  // The plot area (inside the axes) in pixels from the bottom left; its
  // width is the envelope's column count.
  int left = 0, bottom = 0, width = 0, height = 0;
  int tick_font = 13, label_font = 14, title_font = 16;  // pixels
  double scale = 1;                                      // of the reference figure, 800 x 500
};

// Fonts grow with the figure; the margins hold the tick labels and titles.
// `scale` > 0 fixes the scale instead (a panel on screen: fonts of the
// screen's size, whatever the panel's).
PlotLayout plot_layout(int width, int height, bool has_title, double scale = 0);
// Widens the left margin (narrowing the plot) until tick labels of `chars`
// characters and the rotated axis title fit beside the axis, within a third
// of `width`: labels are never cut or drawn over the title.
void fit_left_labels(PlotLayout& l, std::size_t chars, int width);

struct Range {
  double min = 0, max = 1;
};
// The finite values' range: [v - 0.5, v + 0.5] when all are v (within 1e-9
// of v, rounding), at least 1e-4 of |v| wide otherwise; `found` false when
// none is finite.
struct DataRange {
  Range range;
  bool found = false;
};
DataRange finite_range(const std::vector<double>& values);
// `r` widened by `fraction` of its width on both sides.
Range padded(Range r, double fraction);

// `r` with each end moved out to a round value (a multiple of a step of 1,
// 2 or 5 times a power of ten, about a sixth of the range) when that widens
// it by at most `fraction` of its width: a time axis from 0 to 7.998 s ends
// at 8.
Range rounded_out(Range r, double fraction);

// Samples with both x and y finite.
std::size_t finite_pairs(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace rotavg::render::detail
