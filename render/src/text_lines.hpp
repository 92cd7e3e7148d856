// A block of text drawn one actor per line: GL2PS exports a single-line
// vtkTextActor as text but turns a multi-line one into paths, and a figure's
// note must stay text in SVG, PDF and EPS. Internal to rotavg::render.
#pragma once

#include <vtkSmartPointer.h>
#include <vtkTextActor.h>

#include <string>
#include <vector>

#include "scene_part.hpp"

class vtkRenderer;

namespace rotavg::render::detail {

class TextLines : public ScenePart {
 public:
  // text: lines separated by '\n'. (x, y): normalized viewport position of
  // the block's top (top) or bottom (!top) edge, at its left (justify 0) or
  // centre (justify 1). font: the text's size, a fraction of FrameMetrics::unit.
  TextLines(const std::string& text, double x, double y, bool top, double font, int justify = 0);

  std::vector<vtkProp*> props() const override;
  // Font size and line positions for the frame's size.
  void layout(vtkRenderer* renderer, const FrameMetrics& metrics) override;
  // The white backdrop (readable over the figure) is raster only: GL2PS would
  // paint it over the text.
  void set_raster_visible(bool on) override;
  // Nothing: GL2PS exports the text as text.
  void add_vector_geometry(VectorGeometry&) const override {}
  void add_footprint(vtkRenderer* renderer, std::vector<ScreenBox>& out) const override;

  // The block's height, a fraction of the window's (> 0 height).
  double height(const FrameMetrics& metrics) const;

  void set_courier();
  void set_bold();
  void set_position(double x, double y);

 private:
  std::vector<vtkSmartPointer<vtkTextActor>> lines_;
  double x_, y_;
  bool top_;
  double font_;
};

}  // namespace rotavg::render::detail
