#include "plot_items.hpp"

#include <vtkBrush.h>
#include <vtkDoubleArray.h>
#include <vtkPen.h>
#include <vtkPlotLine.h>
#include <vtkPlotPoints.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "plot_envelope.hpp"
#include "plot_gaps.hpp"

namespace rotavg::render::detail {
namespace {

struct Rgb8 {
  unsigned char r, g, b;
};
constexpr Rgb8 kSelected{0, 114, 178};    // Okabe-Ito blue
constexpr Rgb8 kExcluded{175, 175, 175};  // dimmed
constexpr Rgb8 kLinkLine{200, 200, 200};  // the line through a partly selected series

// x and y as a two-column table, the input of a plot.
vtkSmartPointer<vtkTable> xy_table(const std::vector<double>& x, const std::vector<double>& y) {
  auto table = vtkSmartPointer<vtkTable>::New();
  vtkNew<vtkDoubleArray> xs, ys;
  xs->SetName("x");
  ys->SetName("y");
  xs->SetNumberOfValues(vtkIdType(x.size()));
  ys->SetNumberOfValues(vtkIdType(y.size()));
  std::copy(x.begin(), x.end(), xs->GetPointer(0));
  std::copy(y.begin(), y.end(), ys->GetPointer(0));
  table->AddColumn(xs);
  table->AddColumn(ys);
  return table;
}

void add_plot(vtkChartXY* chart, vtkPlot* plot, const vtkSmartPointer<vtkTable>& table) {
  plot->SetInputData(table, 0, 1);
  plot->SetSelectable(false);
  chart->AddPlot(plot);
}

// One vertical segment per non-empty column, at its centre, at least a pixel
// tall so a column of equal values still shows; and where a column's last
// sample and the next non-empty column's first are neighbours in the data,
// the line between them, so a steep curve stays one line (as the line through
// all samples would be drawn, pixel for pixel), unless a gap in x is between
// them (plot_gaps.hpp).
void add_envelope(vtkChartXY* chart, const Envelope& e, Range x, double y_per_pixel, Rgb8 color,
                  float width, const std::vector<double>& xs_data, double max_step) {
  const int columns = int(e.count.size());
  const double w = (x.max - x.min) / columns;
  std::vector<double> xs, ys;
  xs.reserve(4 * e.count.size());
  ys.reserve(4 * e.count.size());
  int previous = -1;
  for (int c = 0; c < columns; ++c) {
    const auto k = std::size_t(c);
    if (e.count[k] == 0) continue;
    const double at = x.min + (c + 0.5) * w;
    const std::size_t from = previous >= 0 ? e.last[std::size_t(previous)] : 0;
    if (previous >= 0 && from + 1 == e.first[k] &&
        !(xs_data[e.first[k]] - xs_data[from] > max_step)) {
      xs.insert(xs.end(), {x.min + (previous + 0.5) * w, at});
      ys.insert(ys.end(), {e.last_y[std::size_t(previous)], e.first_y[k]});
    }
    previous = c;
    double lo = e.lo[k], hi = e.hi[k];
    if (hi - lo < y_per_pixel) {
      const double mid = 0.5 * (lo + hi);
      lo = mid - 0.5 * y_per_pixel;
      hi = mid + 0.5 * y_per_pixel;
    }
    xs.insert(xs.end(), {at, at});
    ys.insert(ys.end(), {lo, hi});
  }
  if (xs.empty()) return;
  vtkNew<vtkPlotLine> segments;
  segments->SetPolyLine(false);  // point pairs: one segment each
  segments->SetMarkerStyle(vtkPlotPoints::NONE);
  segments->GetPen()->SetColor(color.r, color.g, color.b);
  segments->GetPen()->SetWidth(width);
  add_plot(chart, segments, xy_table(xs, ys));
}

// The samples of `series` whose flag is `flag` (all when there are no flags).
void take(const PlotSeries& s, bool flag, std::vector<double>& xs, std::vector<double>& ys) {
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (!std::isfinite(s.x[i]) || !std::isfinite(s.y[i])) continue;
    if (!s.selected.empty() && bool(s.selected[i]) != flag) continue;
    xs.push_back(s.x[i]);
    ys.push_back(s.y[i]);
  }
}

void add_markers(vtkChartXY* chart, const PlotSeries& s, bool flag, Rgb8 color, float size) {
  std::vector<double> xs, ys;
  take(s, flag, xs, ys);
  if (xs.empty()) return;
  vtkNew<vtkPlotPoints> points;
  points->SetMarkerStyle(vtkPlotPoints::CIRCLE);
  points->SetMarkerSize(size);
  points->GetPen()->SetColor(color.r, color.g, color.b);
  points->GetBrush()->SetColor(color.r, color.g, color.b);
  add_plot(chart, points, xy_table(xs, ys));
}

void add_line(vtkChartXY* chart, const PlotSeries& s, Rgb8 color, float width) {
  std::vector<double> xs, ys;
  take(s, true, xs, ys);
  if (!s.selected.empty()) take(s, false, xs, ys);
  // In x order, through every sample (a time series is already in order).
  std::vector<std::size_t> order(xs.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](auto a, auto b) { return xs[a] < xs[b]; });
  std::vector<double> ox, oy;
  for (const std::size_t i : order) {
    ox.push_back(xs[i]);
    oy.push_back(ys[i]);
  }
  // One line per run between gaps in x (plot_gaps.hpp).
  const double max_step = joined_step(s.x);
  for (std::size_t begin = 0, end = 1; begin < ox.size(); begin = end++) {
    while (end < ox.size() && !(ox[end] - ox[end - 1] > max_step)) ++end;
    if (end - begin < 2) continue;
    vtkNew<vtkPlotLine> line;
    line->SetMarkerStyle(vtkPlotPoints::NONE);
    line->GetPen()->SetColor(color.r, color.g, color.b);
    line->GetPen()->SetWidth(width);
    add_plot(chart, line,
             xy_table({ox.begin() + std::ptrdiff_t(begin), ox.begin() + std::ptrdiff_t(end)},
                      {oy.begin() + std::ptrdiff_t(begin), oy.begin() + std::ptrdiff_t(end)}));
  }
}

}  // namespace

bool draws_envelope(std::size_t samples, const PlotLayout& layout) {
  return samples > std::size_t(layout.width);
}

Range plot_x_range(Range data, bool envelope) {
  return rounded_out(envelope ? data : padded(data, 0.02), 0.04);
}

void set_series_plots(vtkChartXY* chart, const PlotSeries& s, const PlotLayout& layout, Range x,
                      Range y) {
  chart->ClearPlots();
  const bool partial =
      !s.selected.empty() && std::find(s.selected.begin(), s.selected.end(), 0) != s.selected.end();
  const float line_px = float(std::max(1.0, 1.5 * layout.scale));
  if (draws_envelope(finite_pairs(s.x, s.y), layout)) {
    const SelectionEnvelopes e = column_envelopes(s.x, s.y, s.selected, x.min, x.max, layout.width);
    const double y_per_pixel = (y.max - y.min) / layout.height;
    // A pixel per column, or the figure's line width in a large one (where
    // one pixel is too faint): the vertical extent stays the column's own.
    const float width = float(std::max(1.0, std::round(layout.scale)));
    const double max_step = joined_step(s.x);
    if (partial) add_envelope(chart, e.excluded, x, y_per_pixel, kExcluded, width, s.x, max_step);
    add_envelope(chart, e.selected, x, y_per_pixel, kSelected, width, s.x, max_step);
    return;
  }
  add_line(chart, s, partial ? kLinkLine : kSelected, line_px);
  const float marker = float(std::clamp(7.0 * layout.scale, 3.0, 20.0));
  if (partial) add_markers(chart, s, false, kExcluded, marker);
  add_markers(chart, s, true, kSelected, marker);
}

}  // namespace rotavg::render::detail
