#include "figure_keys.hpp"

#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCoordinate.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper2D.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>

#include "box_axes.hpp"
#include "rotavg/core/text.hpp"
#include "scene_actors.hpp"

namespace rotavg::render::detail {
namespace {

unsigned char byte(double v) { return static_cast<unsigned char>(std::lround(255 * v)); }

}  // namespace

RectLayer::RectLayer() : actor_(vtkSmartPointer<vtkActor2D>::New()) {
  auto mapper = vtkSmartPointer<vtkPolyDataMapper2D>::New();
  mapper->SetInputData(vtkSmartPointer<vtkPolyData>::New());
  mapper->SetScalarModeToUseCellData();
  actor_->SetMapper(mapper);
  actor_->PickableOff();
}

void RectLayer::set(std::vector<ScreenRect> rects) {
  rects_ = std::move(rects);
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> polys, lines;
  vtkNew<vtkUnsignedCharArray> colors;
  colors->SetNumberOfComponents(4);
  // Cell data runs over verts, lines, polys in that order: polys first here
  // would mismatch, so colours are collected per kind and joined.
  std::vector<std::array<unsigned char, 4>> line_colors, poly_colors;
  for (const auto& r : rects_) {
    const vtkIdType base = points->GetNumberOfPoints();
    points->InsertNextPoint(r.x0, r.y0, 0);
    points->InsertNextPoint(r.x1, r.y0, 0);
    points->InsertNextPoint(r.x1, r.y1, 0);
    points->InsertNextPoint(r.x0, r.y1, 0);
    if (r.fill_opacity > 0) {
      const vtkIdType quad[4] = {base, base + 1, base + 2, base + 3};
      polys->InsertNextCell(4, quad);
      poly_colors.push_back({byte(r.fill.r), byte(r.fill.g), byte(r.fill.b), byte(r.fill_opacity)});
    }
    if (r.edge_px > 0) {
      const vtkIdType loop[5] = {base, base + 1, base + 2, base + 3, base};
      lines->InsertNextCell(5, loop);
      line_colors.push_back({byte(r.edge.r), byte(r.edge.g), byte(r.edge.b), 255});
    }
  }
  for (const auto& c : line_colors) colors->InsertNextTypedTuple(c.data());
  for (const auto& c : poly_colors) colors->InsertNextTypedTuple(c.data());
  auto* mapper = vtkPolyDataMapper2D::SafeDownCast(actor_->GetMapper());
  auto* data = vtkPolyData::SafeDownCast(mapper->GetInput());
  data->SetPoints(points);
  data->SetLines(lines);
  data->SetPolys(polys);
  data->GetCellData()->SetScalars(colors);
  data->Modified();
}

void RectLayer::add_to(VectorGeometry& out) const {
  out.rects.insert(out.rects.end(), rects_.begin(), rects_.end());
}

namespace {

// `text` cut at spaces into lines of at most `width` characters (a longer
// word stays whole).
std::vector<std::string> wrap(const std::string& text, std::size_t width) {
  std::vector<std::string> lines;
  std::string line;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    const std::string word = text.substr(start, end - start);
    if (!line.empty() && utf8_length(line) + 1 + utf8_length(word) > width) {
      lines.push_back(line);
      line.clear();
    }
    line += (line.empty() ? "" : " ") + word;
    start = end + 1;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

}  // namespace

Legend::Legend(const std::vector<LegendEntry>& entries) {
  // Notes wrap to the width of the widest method entry (its swatch counted).
  std::size_t width = 32;
  for (const auto& e : entries)
    if (e.swatch) width = std::max(width, utf8_length(e.text) + 6);
  for (const auto& e : entries) {
    if (e.swatch) {
      entries_.push_back(e);
      continue;
    }
    for (const std::string& line : wrap(e.text, width)) entries_.push_back({line, e.color, false});
  }
  for (const auto& e : entries_) texts_.push_back(make_display_text(e.text, 0, false));
}

std::vector<vtkProp*> Legend::props() const {
  std::vector<vtkProp*> out = {shapes_.actor()};
  for (const auto& t : texts_) out.push_back(t);
  return out;
}

void Legend::layout(vtkRenderer* renderer, const FrameMetrics& metrics) {
  const int font_px = metrics.font_px(0.02);
  const double w = metrics.width, h = metrics.height;
  double longest = 1;  // in characters, a note's counting the swatch's room too
  for (const auto& e : entries_)
    longest = std::max(longest, double(utf8_length(e.text)) - (e.swatch ? 0.0 : 2 * 2.8));
  // Box: at most 0.3 of the width, its right edge at 0.99 w, its top at
  // 0.92 h; the text shrinks to fit and the box to the text.
  const double swatch_em = 2.2, gap_em = 0.6, pad_em = 0.8;
  const double em_per_char = 0.55;  // DejaVu Sans's mean advance, in ems (a little generous)
  const double box_ems = 2 * pad_em + swatch_em + gap_em + em_per_char * longest;
  double box_h_ems = 2 * pad_em;  // as box_h below, in ems
  for (const auto& e : entries_) box_h_ems += e.swatch ? 1.9 : 1.35;
  // At most 0.3 of the width and 0.55 of the height (a short view keeps room for the
  // colour bar under the box, which else stands beside it). Not below 9 logical pixels
  // (the box grows instead) while it fits in the view (0.88 of its height): a box cut at
  // the view's edge would lose rows.
  const int readable = metrics.font_px(0);
  const int fit_w = std::max(readable, std::min(font_px, int(std::floor(0.3 * w / box_ems))));
  const int font = std::max({6, std::min(fit_w, int(std::floor(0.55 * h / box_h_ems))),
                             std::min(readable, int(std::floor(0.88 * h / box_h_ems)))});
  // A method's line is taller than a note's: its swatch needs air.
  const double line = 1.9 * font, note_line = 1.35 * font, pad = pad_em * font;
  // The estimate errs for lines of wide letters: the box is at least as wide
  // as the text measured, so no line runs out of it (or off the figure).
  double box_w = box_ems * font;
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    texts_[i]->GetTextProperty()->SetFontSize(metrics.font_size(font));
    double b[4];
    texts_[i]->GetBoundingBox(renderer, b);
    const double indent = entries_[i].swatch ? (swatch_em + gap_em) * font : 0.0;
    box_w = std::max(box_w, 2 * pad + indent + (b[1] - b[0]));
  }
  const double x0 = 0.99 * w - box_w, top = 0.92 * h;
  double box_h = 2 * pad;
  for (const auto& e : entries_) box_h += e.swatch ? line : note_line;
  bottom_px_ = top - box_h;
  box_ = {x0, top - box_h, x0 + box_w, top};
  std::vector<ScreenRect> rects;
  rects.push_back({x0, top - box_h, x0 + box_w, top, {1, 1, 1}, 0.0, {0.6, 0.6, 0.6}, 1});
  double y = top - pad;  // the top of the next entry's line
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const double step = entries_[i].swatch ? line : note_line;
    const double cy = y - 0.5 * step;
    y -= step;
    const double sx = x0 + pad;
    texts_[i]->GetTextProperty()->SetFontSize(metrics.font_size(font));
    if (!entries_[i].swatch) {
      texts_[i]->SetDisplayPosition(int(std::lround(sx)), int(std::lround(cy)));
      continue;
    }
    rects.push_back({sx,
                     cy - 0.2 * font,
                     sx + swatch_em * font,
                     cy + 0.2 * font,
                     entries_[i].color,
                     1.0,
                     {},
                     0});
    texts_[i]->SetDisplayPosition(int(std::lround(sx + (swatch_em + gap_em) * font)),
                                  int(std::lround(cy)));
  }
  shapes_.set(std::move(rects));
}

ColorBar::ColorBar(vtkLookupTable* lut, const std::string& title, const std::vector<double>& ticks,
                   const Legend* above)
    : lut_(lut), title_(std::make_unique<TextLines>(title, 0, 0, false, 0.022, 1)), above_(above) {
  title_->set_bold();
  const double step = ticks.size() > 1 ? ticks[1] - ticks[0] : 1.0;
  for (double v : ticks) labels_.push_back(make_display_text(tick_label(v, step), 2, true));
}

std::vector<vtkProp*> ColorBar::props() const {
  std::vector<vtkProp*> out = {shapes_.actor()};
  for (const auto& l : labels_) out.push_back(l);
  for (vtkProp* t : title_->props()) out.push_back(t);
  return out;
}

void ColorBar::set_raster_visible(bool on) {
  shapes_.actor()->SetVisibility(on);
  title_->set_raster_visible(on);
}

void ColorBar::layout(vtkRenderer* renderer, const FrameMetrics& metrics) {
  const int title_px = metrics.font_px(0.022), label_px = metrics.font_px(0.02);
  const double w = metrics.width, h = metrics.height;
  // The bar: x from 0.945 w, 0.033 w wide; y from 0.08 h to 0.44 h.
  double x1 = 0.978 * w;
  // Under the legend when that reaches down (notes, many methods): the title
  // and a gap below its box. When that leaves the bar less than 0.15 h (a short
  // view, whose legend is as small as its text can be), it goes left of the box.
  const double y0 = 0.08 * h;
  double y1 = 0.44 * h;
  if (above_) {
    const double under = above_->bottom_px() - title_->height(metrics) * h - title_px;
    if (under >= y0 + 0.15 * h)
      y1 = std::min(y1, under);
    else
      x1 = above_->box().x0 - 1.5 * label_px;
  }
  const double x0 = x1 - 0.033 * w;
  constexpr int kBands = 64;  // smooth to the eye, few paths
  double range[2];
  lut_->GetTableRange(range);
  std::vector<ScreenRect> rects;
  for (int k = 0; k < kBands; ++k) {
    Rgb c;
    lut_->GetColor(range[0] + (range[1] - range[0]) * (k + 0.5) / kBands, &c.r);
    const double a = y0 + (y1 - y0) * k / kBands, b = y0 + (y1 - y0) * (k + 1) / kBands;
    rects.push_back({x0, a, x1, b + (k + 1 < kBands ? 0.5 : 0.0), c, 1.0, {}, 0});
  }
  shapes_.set(std::move(rects));
  for (std::size_t k = 0; k < labels_.size(); ++k) {
    labels_[k]->GetTextProperty()->SetFontSize(metrics.font_size(label_px));
    const double y = y0 + (y1 - y0) * double(k) / double(labels_.size() - 1);
    labels_[k]->SetDisplayPosition(int(std::lround(x0 - 0.5 * label_px)), int(std::lround(y)));
  }
  bar_ = {x0 - 0.5 * label_px - 3.0 * label_px, y0 - label_px, x1, y1 + label_px};
  title_->set_position(0.5 * (x0 + x1) / w - 0.03, (y1 + 0.8 * title_px) / h);
  title_->layout(renderer, metrics);
}

void ColorBar::add_footprint(vtkRenderer* renderer, std::vector<ScreenBox>& out) const {
  out.push_back(bar_);
  title_->add_footprint(renderer, out);
}

}  // namespace rotavg::render::detail
