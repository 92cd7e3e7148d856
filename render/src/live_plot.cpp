#include "rotavg/render/live_plot.hpp"

#include <vtkAxis.h>
#include <vtkBrush.h>
#include <vtkChartXY.h>
#include <vtkDoubleArray.h>
#include <vtkPen.h>
#include <vtkPlotLine.h>
#include <vtkPlotPoints.h>
#include <vtkSmartPointer.h>
#include <vtkTable.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "plot_chart.hpp"

namespace rotavg::render {
namespace {

// The selection's magenta, as the 3-D view's highlight (no method uses it).
constexpr unsigned char kMarker[3] = {217, 0, 217};
constexpr unsigned char kBrush[4] = {230, 159, 0, 70};  // Okabe-Ito orange, translucent

vtkSmartPointer<vtkTable> table(std::initializer_list<const char*> names, int rows) {
  auto t = vtkSmartPointer<vtkTable>::New();
  for (const char* name : names) {
    vtkNew<vtkDoubleArray> a;
    a->SetName(name);
    a->SetNumberOfValues(rows);
    a->Fill(0);
    t->AddColumn(a);
  }
  return t;
}

void set(vtkTable* t, int column, int row, double v) {
  vtkDoubleArray::SafeDownCast(t->GetColumn(column))->SetValue(row, v);
}

}  // namespace

struct LivePlot::Impl {
  detail::PlotChart chart;
  vtkSmartPointer<vtkTable> line_data = table({"x", "y"}, 2), dot_data = table({"x", "y"}, 1),
                            band_data = table({"x", "y"}, 0);
  // Made anew for each layout: a plot the chart has cleared and is given
  // again is not drawn (VTK 9.1).
  vtkSmartPointer<vtkPlotLine> line;
  vtkSmartPointer<vtkPlotPoints> dot;
  // One vertical segment per pixel column of the range: a fill (VTK 9.1's
  // vtkPlotArea draws nothing here).
  vtkSmartPointer<vtkPlotLine> band;
  double scale = 1;

  void make_plots() {
    line = vtkSmartPointer<vtkPlotLine>::New();
    line->SetInputData(line_data, 0, 1);
    line->SetMarkerStyle(vtkPlotPoints::NONE);
    line->GetPen()->SetColor(kMarker[0], kMarker[1], kMarker[2]);
    line->GetPen()->SetWidth(float(std::max(1.0, 1.5 * scale)));
    dot = vtkSmartPointer<vtkPlotPoints>::New();
    dot->SetInputData(dot_data, 0, 1);
    dot->SetMarkerStyle(vtkPlotPoints::CIRCLE);
    dot->SetMarkerSize(float(std::clamp(9.0 * scale, 4.0, 24.0)));
    dot->GetPen()->SetColor(kMarker[0], kMarker[1], kMarker[2]);
    dot->GetBrush()->SetColor(kMarker[0], kMarker[1], kMarker[2]);
    band = vtkSmartPointer<vtkPlotLine>::New();
    band->SetInputData(band_data, 0, 1);
    band->SetPolyLine(false);  // point pairs: one segment each
    band->SetMarkerStyle(vtkPlotPoints::NONE);
    band->GetPen()->SetColor(kBrush[0], kBrush[1], kBrush[2], kBrush[3]);
    band->GetPen()->SetWidth(1);
    for (vtkPlot* p :
         {static_cast<vtkPlot*>(line), static_cast<vtkPlot*>(dot), static_cast<vtkPlot*>(band)}) {
      p->SetSelectable(false);
      p->SetVisible(false);
    }
  }
  vtkAxis* axis(int which) const { return chart.chart()->GetAxis(which); }
};

LivePlot::LivePlot() : impl_(std::make_unique<Impl>()) { impl_->make_plots(); }
LivePlot::~LivePlot() = default;

vtkChartXY* LivePlot::chart() const { return impl_->chart.chart(); }

void LivePlot::attach(vtkRenderWindow* window) { impl_->chart.attach(window); }

void LivePlot::set_series(PlotSeries series, int width, int height, double scale) {
  series_ = std::move(series);
  has_series_ = true;
  try {
    lay_out(width, height, scale);
  } catch (const std::invalid_argument&) {
    clear();
    throw;
  }
}

void LivePlot::clear() {
  series_ = PlotSeries{};
  has_series_ = false;
  marker_.reset();
  brush_.reset();
  chart()->ClearPlots();
}

void LivePlot::resize(int width, int height, double scale) {
  if (has_series_) lay_out(width, height, scale);
}

void LivePlot::lay_out(int width, int height, double scale) {
  impl_->scale = scale;
  impl_->chart.set_series(series_, width, height, detail::TextEncoding::utf8, scale);
  ++layouts_;
  add_overlays();
}

// After the series' own plots (set_series clears the chart's): the band
// over the data, the marker over both.
void LivePlot::add_overlays() {
  impl_->make_plots();
  vtkChartXY* c = chart();
  c->AddPlot(impl_->band);
  c->AddPlot(impl_->line);
  c->AddPlot(impl_->dot);
  set_marker(marker_);
  set_brush(brush_);
}

void LivePlot::set_marker(std::optional<std::size_t> sample) {
  if (sample && (!has_series_ || *sample >= series_.x.size() || !std::isfinite(series_.x[*sample])))
    sample.reset();
  marker_ = sample;
  impl_->line->SetVisible(bool(sample));
  impl_->dot->SetVisible(sample && std::isfinite(series_.y[*sample]));
  if (!sample) return;
  const double x = series_.x[*sample];
  vtkAxis* y = impl_->axis(vtkAxis::LEFT);
  vtkTable* line = impl_->line_data;
  set(line, 0, 0, x);
  set(line, 0, 1, x);
  set(line, 1, 0, y->GetMinimum());
  set(line, 1, 1, y->GetMaximum());
  line->Modified();
  set(impl_->dot_data, 0, 0, x);
  set(impl_->dot_data, 1, 0, series_.y[*sample] - impl_->chart.y_offset());
  impl_->dot_data->Modified();
}

void LivePlot::set_brush(std::optional<std::pair<double, double>> range) {
  if (!has_series_) range.reset();
  brush_ = range;
  impl_->band->SetVisible(bool(range));
  if (!range) return;
  const vtkRectf r = chart()->GetSize();
  const double lo = display_x(std::min(range->first, range->second));
  const double hi = display_x(std::max(range->first, range->second));
  const int c0 = int(std::floor(std::max(lo, double(r.GetX()))));
  const int c1 = int(std::ceil(std::min(hi, double(r.GetX() + r.GetWidth()))));
  vtkAxis* y = impl_->axis(vtkAxis::LEFT);
  vtkTable* band = impl_->band_data;
  const int columns = std::max(0, c1 - c0);
  band->SetNumberOfRows(2 * columns);
  for (int c = 0; c < columns; ++c) {
    const double x = data_x(c0 + c + 0.5);
    set(band, 0, 2 * c, x);
    set(band, 0, 2 * c + 1, x);
    set(band, 1, 2 * c, y->GetMinimum());
    set(band, 1, 2 * c + 1, y->GetMaximum());
  }
  band->Modified();
}

double LivePlot::data_x(double display_x) const {
  const vtkRectf r = chart()->GetSize();
  vtkAxis* x = impl_->axis(vtkAxis::BOTTOM);
  return x->GetMinimum() +
         (display_x - r.GetX()) / r.GetWidth() * (x->GetMaximum() - x->GetMinimum());
}

double LivePlot::display_x(double value) const {
  const vtkRectf r = chart()->GetSize();
  vtkAxis* x = impl_->axis(vtkAxis::BOTTOM);
  return r.GetX() + (value - x->GetMinimum()) / (x->GetMaximum() - x->GetMinimum()) * r.GetWidth();
}

double LivePlot::display_y(double value) const {
  const vtkRectf r = chart()->GetSize();
  vtkAxis* y = impl_->axis(vtkAxis::LEFT);
  const double drawn = value - impl_->chart.y_offset();  // as the chart draws it
  return r.GetY() + (drawn - y->GetMinimum()) / (y->GetMaximum() - y->GetMinimum()) * r.GetHeight();
}

bool LivePlot::in_plot_area(double display_x, double display_y) const {
  const vtkRectf r = chart()->GetSize();
  return display_x >= r.GetX() && display_x <= r.GetX() + r.GetWidth() && display_y >= r.GetY() &&
         display_y <= r.GetY() + r.GetHeight();
}

std::optional<std::size_t> LivePlot::nearest_sample(double display_x, double display_y) const {
  if (!has_series_) return std::nullopt;
  const vtkRectf r = chart()->GetSize();
  vtkAxis* xa = impl_->axis(vtkAxis::BOTTOM);
  vtkAxis* ya = impl_->axis(vtkAxis::LEFT);
  // Pixels per unit on each axis: the distance is measured on screen.
  const double sx = r.GetWidth() / (xa->GetMaximum() - xa->GetMinimum());
  const double sy = r.GetHeight() / (ya->GetMaximum() - ya->GetMinimum());
  const double x0 = xa->GetMinimum() + (display_x - r.GetX()) / sx;
  const double y0 = ya->GetMinimum() + (display_y - r.GetY()) / sy + impl_->chart.y_offset();
  std::optional<std::size_t> best;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < series_.x.size(); ++i) {
    const double dx = (series_.x[i] - x0) * sx, dy = (series_.y[i] - y0) * sy;
    const double d = dx * dx + dy * dy;  // NaN for a sample not drawn: never less
    if (d < best_d) {
      best_d = d;
      best = i;
    }
  }
  return best;
}

}  // namespace rotavg::render
