// 2-D plots of one value per sample (the paper's Fig. 3, right: the pendulum
// angle against time), drawn with VTK's charts (vtkChartXY in a
// vtkContextView) in the same headless window as the 3-D figure
// (snapshot.hpp): PNG, or SVG/PDF/EPS with text as text and curves as paths.
//
// A series with more samples than the plot has pixel columns is drawn as the
// exact per-column envelope (each column's min and max of y, plot_envelope.hpp);
// a smaller one as a line with a marker per sample. Excluded samples are drawn
// in grey under the selected ones, which are in colour.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "rotavg/render/snapshot.hpp"

namespace rotavg::render {

struct PlotSeries {
  std::vector<double> x, y;             // one pair per sample; non-finite pairs are not drawn
  std::vector<std::uint8_t> selected;   // empty: all selected; else one flag per sample
  std::string x_label, y_label, title;  // UTF-8
  bool x_whole = false;                 // x counts (a sample index): no ticks between whole values
};

struct PlotOptions {
  int width = 1600, height = 1000;  // pixels (points for PDF and EPS), as snapshot.hpp's bounds
  Backend backend = Backend::osmesa;
};

// Throws std::invalid_argument for a bad size, x and y (or selected) of
// different lengths, or no finite sample; std::runtime_error when the
// backend is unavailable; RenderError when VTK reports an error.
Image render_plot(const PlotSeries& series, const PlotOptions& options = {});

// Writes the plot to `path` in `format` through io::OutputFile (atomically;
// nothing is left on error). Throws as render_plot, and io::OutputError for a
// path that cannot be written.
void export_plot(const PlotSeries& series, FigureFormat format, const PlotOptions& options,
                 const std::string& path);

}  // namespace rotavg::render
