// A block of text drawn one actor per line: GL2PS exports a single-line
// vtkTextActor as text but turns a multi-line one into paths, and a figure's
// note must stay text in SVG, PDF and EPS. Internal to rotavg::render.
#pragma once

#include <vtkSmartPointer.h>
#include <vtkTextActor.h>

#include <string>
#include <vector>

class vtkRenderer;

namespace rotavg::render::detail {

class TextLines {
 public:
  // text: lines separated by '\n'. (x, y): normalized viewport position of
  // the block's top (top) or bottom (!top) edge, at its left (justify 0) or
  // centre (justify 1).
  TextLines(const std::string& text, double x, double y, bool top, int justify = 0);

  const std::vector<vtkSmartPointer<vtkTextActor>>& actors() const { return lines_; }

  // Font size and line positions for the renderer's size; the white backdrop
  // (readable over the figure) is left out while `exporting`, where GL2PS
  // would paint it over the text.
  void layout(vtkRenderer* renderer, int font_px, bool exporting);

  void set_courier();
  void set_bold();
  void set_position(double x, double y);

 private:
  std::vector<vtkSmartPointer<vtkTextActor>> lines_;
  double x_, y_;
  bool top_;
};

}  // namespace rotavg::render::detail
