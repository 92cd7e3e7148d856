#include "plot_chart.hpp"

#include <vtkAxis.h>
#include <vtkContextScene.h>
#include <vtkDoubleArray.h>
#include <vtkPen.h>
#include <vtkRenderWindow.h>
#include <vtkRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkStringArray.h>
#include <vtkTextProperty.h>

#include <cmath>
#include <stdexcept>

#include "plot_items.hpp"
#include "plot_layout.hpp"
#include "plot_ticks.hpp"
#include "scene_actors.hpp"

namespace rotavg::render::detail {
namespace {

constexpr double kText[3] = {0.1, 0.1, 0.1};

void style_text(vtkTextProperty* p, int size, bool bold) {
  set_face(p, bold ? Face::bold : Face::regular);
  p->SetFontSize(size);
  p->SetColor(kText[0], kText[1], kText[2]);
}

// The axis shows `range` of the values, drawn at value - `offset`.
void style_axis(vtkAxis* axis, const std::string& title, Range range, const PlotLayout& l,
                bool horizontal, bool whole, double offset = 0) {
  axis->SetTitle(title);
  axis->SetBehavior(vtkAxis::FIXED);
  axis->SetRange(range.min - offset, range.max - offset);
  const Ticks ticks =
      round_ticks(range, horizontal ? l.width : l.height, l.tick_font, horizontal, whole);
  vtkNew<vtkDoubleArray> at;
  vtkNew<vtkStringArray> labels;
  for (std::size_t i = 0; i < ticks.at.size(); ++i) {
    at->InsertNextValue(ticks.at[i] - offset);
    labels->InsertNextValue(ticks.labels[i]);
  }
  axis->SetCustomTickPositions(at, labels);
  style_text(axis->GetLabelProperties(), l.tick_font, false);
  style_text(axis->GetTitleProperties(), l.label_font, false);
  axis->SetTickLength(float(std::max(3.0, 6 * l.scale)));
  axis->GetPen()->SetColor(60, 60, 60);
  axis->GetPen()->SetWidth(float(std::max(1.0, l.scale)));
  axis->GetGridPen()->SetColor(225, 225, 225);
  axis->GetGridPen()->SetWidth(float(std::max(1.0, l.scale)));
  axis->SetGridVisible(true);
}

void check_series(const PlotSeries& s) {
  if (s.x.size() != s.y.size())
    throw std::invalid_argument("plot: " + std::to_string(s.x.size()) + " x values but " +
                                std::to_string(s.y.size()) + " y values");
  if (!s.selected.empty() && s.selected.size() != s.x.size())
    throw std::invalid_argument("plot: " + std::to_string(s.selected.size()) +
                                " selection flags for " + std::to_string(s.x.size()) + " samples");
  if (finite_pairs(s.x, s.y) == 0)
    throw std::invalid_argument("plot: no sample has a finite x and y");
}

}  // namespace

PlotChart::PlotChart()
    : view_(vtkSmartPointer<vtkContextView>::New()), chart_(vtkSmartPointer<vtkChartXY>::New()) {
  view_->GetScene()->AddItem(chart_);
  view_->GetRenderer()->SetBackground(1, 1, 1);
  chart_->SetLayoutStrategy(vtkChart::AXES_TO_RECT);  // the plot area is ours: one pixel per column
  chart_->SetShowLegend(false);
  chart_->SetAutoAxes(false);
  chart_->GetAxis(vtkAxis::TOP)->SetVisible(false);
  chart_->GetAxis(vtkAxis::RIGHT)->SetVisible(false);
  chart_->SetActionToButton(vtkChart::PAN, -1);  // a figure, not an interactive chart
}

PlotChart::~PlotChart() = default;

void PlotChart::attach(vtkRenderWindow* window) {
  vtkRenderWindowInteractor* own = window->GetInteractor();
  view_->SetRenderWindow(window);
  // The view hands its (X) interactor to a window without one, which would
  // start it on the first render: a figure has no interaction, and no
  // display; the GUI's panel has its own interactor and handles its mouse.
  window->SetInteractor(own);
}

void PlotChart::set_series(const PlotSeries& s, int width, int height, TextEncoding encoding,
                           double scale) {
  check_series(s);
  PlotLayout l = plot_layout(width, height, !s.title.empty(), scale);
  const DataRange yd = finite_range(s.y);
  const Range y = padded(yd.range, 0.04);
  std::size_t chars = 1;  // the y labels' width sets the left margin
  for (const std::string& label : round_ticks(y, l.height, l.tick_font, false, false).labels)
    chars = std::max(chars, label.size());
  fit_left_labels(l, chars, width);
  const DataRange xd = finite_range(s.x);
  const bool envelope = draws_envelope(finite_pairs(s.x, s.y), l);
  const Range x = plot_x_range(xd.range, envelope);

  chart_->SetSize(vtkRectf(float(l.left), float(l.bottom), float(l.width), float(l.height)));
  chart_->SetTitle(encode_text(s.title, encoding));
  style_text(chart_->GetTitleProperties(), l.title_font, true);
  style_axis(chart_->GetAxis(vtkAxis::BOTTOM), encode_text(s.x_label, encoding), x, l, true,
             s.x_whole);
  // VTK 9.1's chart draws nothing of a series far from 0 against its span
  // (values 100.0 to 100.4, measured): such a series is drawn less its
  // middle, and its labels say the values.
  const double mid = 0.5 * (y.min + y.max);
  y_offset_ = std::abs(mid) > 10 * (y.max - y.min) ? mid : 0.0;
  style_axis(chart_->GetAxis(vtkAxis::LEFT), encode_text(s.y_label, encoding), y, l, false, false,
             y_offset_);
  if (y_offset_ == 0) {
    set_series_plots(chart_, s, l, x, y);
    return;
  }
  PlotSeries shifted = s;
  for (double& v : shifted.y) v -= y_offset_;
  set_series_plots(chart_, shifted, l, x, {y.min - y_offset_, y.max - y_offset_});
}

}  // namespace rotavg::render::detail
