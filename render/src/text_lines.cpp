#include "text_lines.hpp"

#include <vtkRenderer.h>
#include <vtkTextProperty.h>

#include <sstream>

#include "scene_actors.hpp"

namespace rotavg::render::detail {

TextLines::TextLines(const std::string& text, double x, double y, bool top, double font,
                     int justify)
    : x_(x), y_(y), top_(top), font_(font) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    lines_.push_back(make_text(line, x, y, justify, top ? 2 : 0, false));
}

std::vector<vtkProp*> TextLines::props() const { return {lines_.begin(), lines_.end()}; }

void TextLines::set_position(double x, double y) {
  x_ = x;
  y_ = y;
}

void TextLines::set_bold() {
  for (auto& l : lines_) set_face(l->GetTextProperty(), Face::bold);
}

double TextLines::height(const FrameMetrics& metrics) const {
  return 1.2 * metrics.font_px(font_) * double(lines_.size()) / metrics.height;
}

void TextLines::layout(vtkRenderer*, const FrameMetrics& metrics) {
  const int font_px = metrics.font_px(font_);
  const double step =  // one line, normalized
      metrics.height > 0 ? 1.2 * font_px / metrics.height : 0.0;
  const std::size_t n = lines_.size();
  for (std::size_t k = 0; k < n; ++k) {
    lines_[k]->GetTextProperty()->SetFontSize(metrics.font_size(font_px));
    const double offset = double(top_ ? k : n - 1 - k) * step;
    lines_[k]->SetPosition(x_, top_ ? y_ - offset : y_ + offset);
  }
}

void TextLines::set_raster_visible(bool on) {
  for (auto& l : lines_) l->GetTextProperty()->SetBackgroundOpacity(on ? 0.8 : 0.0);
}

void TextLines::set_courier() {
  for (auto& l : lines_) set_face(l->GetTextProperty(), Face::mono);
}

void TextLines::add_footprint(vtkRenderer* renderer, std::vector<ScreenBox>& out) const {
  for (const auto& l : lines_) {
    const ScreenBox b = text_box(l, renderer);
    if (b.x1 > b.x0) out.push_back(b);
  }
}

}  // namespace rotavg::render::detail
