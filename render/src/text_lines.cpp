#include "text_lines.hpp"

#include <vtkRenderer.h>
#include <vtkTextProperty.h>

#include <sstream>

#include "scene_actors.hpp"

namespace rotavg::render::detail {

TextLines::TextLines(const std::string& text, double x, double y, bool top, int justify)
    : x_(x), y_(y), top_(top) {
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    lines_.push_back(make_text(line, x, y, justify, top ? 2 : 0, false));
}

void TextLines::set_position(double x, double y) {
  x_ = x;
  y_ = y;
}

void TextLines::set_bold() {
  for (auto& l : lines_) l->GetTextProperty()->BoldOn();
}

void TextLines::layout(vtkRenderer* renderer, int font_px, bool exporting) {
  const int* size = renderer->GetSize();
  const double step = size[1] > 0 ? 1.2 * font_px / size[1] : 0.0;  // one line, normalized
  const std::size_t n = lines_.size();
  for (std::size_t k = 0; k < n; ++k) {
    auto* p = lines_[k]->GetTextProperty();
    p->SetFontSize(font_px);
    p->SetBackgroundOpacity(exporting ? 0.0 : 0.8);
    const double offset = double(top_ ? k : n - 1 - k) * step;
    lines_[k]->SetPosition(x_, top_ ? y_ - offset : y_ + offset);
  }
}

void TextLines::set_courier() {
  for (auto& l : lines_) l->GetTextProperty()->SetFontFamilyToCourier();
}

}  // namespace rotavg::render::detail
