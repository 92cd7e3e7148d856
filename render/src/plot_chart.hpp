// The VTK chart of a PlotSeries: a vtkChartXY in a vtkContextView, laid out
// for one window size, showing the series as an envelope or as a line with
// markers. Kept between redraws (the GUI's panel, the benchmark): set_series
// recomputes only the plotted data. Internal to rotavg::render.
#pragma once

#include <vtkChartXY.h>
#include <vtkContextView.h>
#include <vtkSmartPointer.h>

#include "rotavg/render/plot.hpp"
#include "vector_text.hpp"

class vtkRenderWindow;

namespace rotavg::render::detail {

class PlotChart {
 public:
  PlotChart();
  ~PlotChart();
  PlotChart(const PlotChart&) = delete;
  PlotChart& operator=(const PlotChart&) = delete;

  // Shows the chart in `window`, which then holds the chart's renderer; the
  // window keeps its interactor (a figure's has none, the GUI's its own).
  void attach(vtkRenderWindow* window);

  // Lays the chart out for `width` x `height` and plots `series`; texts are
  // written in `encoding` (a PDF's or EPS's fonts); `scale` as plot_layout's.
  // Throws std::invalid_argument as render_plot.
  void set_series(const PlotSeries& series, int width, int height,
                  TextEncoding encoding = TextEncoding::utf8, double scale = 0);

  vtkChartXY* chart() const { return chart_; }
  // The chart draws y at y - y_offset() (see set_series); 0 for most series.
  double y_offset() const { return y_offset_; }

 private:
  double y_offset_ = 0;
  vtkSmartPointer<vtkContextView> view_;
  vtkSmartPointer<vtkChartXY> chart_;
};

}  // namespace rotavg::render::detail
