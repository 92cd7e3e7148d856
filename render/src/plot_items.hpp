// The plotted data of a chart: envelopes of a large series, or a line with
// markers for a small one, selected samples in colour over excluded ones in
// grey. Internal to rotavg::render.
#pragma once

#include <vtkChartXY.h>

#include <cstddef>

#include "plot_layout.hpp"
#include "rotavg/render/plot.hpp"

namespace rotavg::render::detail {

// Whether `samples` finite samples are drawn as envelopes: more than the
// plot's pixel columns.
bool draws_envelope(std::size_t samples, const PlotLayout& layout);

// The x range the axis shows (and an envelope's columns divide): the data's,
// a little wider around markers (so none is cut at an end), rounded out.
Range plot_x_range(Range data, bool envelope);

// Replaces `chart`'s plots with those of `series`, on axes showing `x` and
// `y` in the plot area of `layout`.
void set_series_plots(vtkChartXY* chart, const PlotSeries& series, const PlotLayout& layout,
                      Range x, Range y);

}  // namespace rotavg::render::detail
