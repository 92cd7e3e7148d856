// A plot kept on screen (the window's plot panel): the chart of rotavg plot
// (plot.hpp) in a render window the caller owns, plus a marked sample (a
// vertical line and a dot) and a brushed x range (a band) drawn over it.
// The marker and the band move without recomputing the plotted data (the
// envelope of 10^6 samples), which only set_series and resize do.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <utility>

#include "rotavg/render/plot.hpp"

class vtkChartXY;
class vtkRenderWindow;

namespace rotavg::render {

class LivePlot {
 public:
  LivePlot();
  ~LivePlot();
  LivePlot(const LivePlot&) = delete;
  LivePlot& operator=(const LivePlot&) = delete;

  // Shows the chart in `window` (which keeps its own interactor).
  void attach(vtkRenderWindow* window);

  // Plots `series` in a window of `width` x `height` pixels; `scale` sizes
  // fonts, margins and lines (1: those of an 800 x 500 figure). Throws
  // std::invalid_argument as render_plot; the chart is then empty.
  void set_series(PlotSeries series, int width, int height, double scale);
  // No series: an empty chart.
  void clear();
  bool has_series() const { return has_series_; }
  const PlotSeries& series() const { return series_; }
  // Lays the series out again for a new window size.
  void resize(int width, int height, double scale);

  // The marked sample; none (or past the series) hides the marker.
  void set_marker(std::optional<std::size_t> sample);
  std::optional<std::size_t> marker() const { return marker_; }
  // The brushed x range [x0, x1]; none hides the band.
  void set_brush(std::optional<std::pair<double, double>> range);
  std::optional<std::pair<double, double>> brush() const { return brush_; }

  // Display pixels (origin bottom left) to the x value there, on the axis's
  // scale (not clamped).
  double data_x(double display_x) const;
  // Whether a display position is inside the plot area (within the axes).
  bool in_plot_area(double display_x, double display_y) const;
  // The sample drawn nearest a display position (pixel distance), none
  // without a series.
  std::optional<std::size_t> nearest_sample(double display_x, double display_y) const;
  // Display position of a value on the x or the y axis.
  double display_x(double x) const;
  double display_y(double y) const;

  // How many times the plotted data was computed (set_series, resize): the
  // marker and the band do not add to it.
  std::size_t layouts() const { return layouts_; }
  vtkChartXY* chart() const;

 private:
  void lay_out(int width, int height, double scale);
  void add_overlays();

  struct Impl;
  std::unique_ptr<Impl> impl_;
  PlotSeries series_;
  bool has_series_ = false;
  std::size_t layouts_ = 0;
  std::optional<std::size_t> marker_;
  std::optional<std::pair<double, double>> brush_;
};

}  // namespace rotavg::render
