// The axes box around the figure: labelled edges with ticks in radians, and a
// grid on the far faces. Built by rotavg itself, not vtkCubeAxesActor, so that
// the same lines reach GL2PS as paths and every label as text (VTK's cube
// axes draw 3-D text, which GL2PS can only rasterise). Internal to
// rotavg::render.
#pragma once

#include <vtkActor.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>

#include <string>
#include <vector>

#include "rotavg/core/rotation.hpp"
#include "rotavg/render/scene.hpp"
#include "scene_part.hpp"

class vtkRenderer;

namespace rotavg::render::detail {

// Tick values for [-half, half]: multiples of a 1-2-2.5-5 step, at most seven.
std::vector<double> axis_ticks(double half);
// Round ticks that cover [lo, hi] (the colour bar's): at most `max_ticks`
// multiples of a 1-2-2.5-5 step, the first at or below lo, the last at or
// above hi; with `whole`, the step is at least 1 (sample indices).
std::vector<double> range_ticks(double lo, double hi, std::size_t max_ticks, bool whole);
// A tick value with as many decimals as the step needs ("-3", "0.5", "-0.25").
std::string tick_label(double value, double step);

struct AxesSegment {
  Vec3 a, b;
  bool grid;  // else an axis edge or tick
};

class BoxAxes : public ScenePart {
 public:
  // labels: edges, ticks and labels; grid: the far faces' grid.
  BoxAxes(double half, bool labels, bool grid);

  std::vector<vtkProp*> props() const override;

  // Lays the box out for the renderer's current camera and size: which edge
  // of each axis carries its labels (the lower one on screen, or the left one
  // for an axis that runs up the screen), the ticks, and the grid on the faces
  // that turn away from the camera.
  void layout(vtkRenderer* renderer, const FrameMetrics& metrics) override;

  // The lines (the labels are text, which GL2PS exports itself).
  void set_raster_visible(bool on) override;
  void add_vector_geometry(VectorGeometry& out) const override;
  // A tick label or title that would fall under a key or the note is hidden.
  void keep_clear(vtkRenderer* renderer, const std::vector<ScreenBox>& keys) override;

  // This frame's lines.
  const std::vector<AxesSegment>& segments() const { return segments_; }

  static Rgb axis_color() { return {0.35, 0.35, 0.35}; }
  static Rgb grid_color() { return {0.86, 0.86, 0.88}; }

 private:
  // Shows text actor `index` with `text`, centred at display (x, y).
  void place_text(std::size_t index, const std::string& text, int font_size, double x, double y);

  double half_;
  bool labels_, grid_;
  std::vector<double> ticks_;
  double step_;
  std::vector<AxesSegment> segments_;
  double edge_px_ = 1;  // the edges' and ticks' width; the grid's is 1
  vtkSmartPointer<vtkActor> axis_lines_, grid_lines_;
  std::vector<vtkSmartPointer<vtkTextActor>> texts_;  // tick labels, then titles
};

}  // namespace rotavg::render::detail
