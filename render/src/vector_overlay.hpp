// Vector output of the 3-D figure for GL2PS. Debian's VTK 9.1 (OpenGL2)
// vectorizes only text: polydata, 3-D or 2-D, reaches GL2PS as nothing. This
// prop, during the exporter's capture pass, projects the points, lines and
// markers to the window and hands them to GL2PS as paths, back to front.
// Internal to rotavg::render.
#pragma once

#include <vtkProp.h>

#include <vector>

#include "rotavg/core/rotation.hpp"
#include "rotavg/render/scene.hpp"

namespace rotavg::render::detail {

struct VectorGeometry {
  struct Dot {
    Vec3 at;
    Rgb color;
    double radius_px;  // on screen
    bool outline;
  };
  struct Segment {
    Vec3 a, b;
    Rgb color;
    bool method_line;  // else a line of the pi ball
  };
  std::vector<Dot> dots;
  std::vector<double> marker_radius_world;  // per dot: > 0 means a world-size marker
  std::vector<Segment> segments;
  struct AxesLine {
    Vec3 a, b;
    Rgb color;
    bool grid;  // else an axis edge or tick
  };
  std::vector<AxesLine> axes;  // the axes box, laid out again every frame
  // An axis-aligned rectangle in display pixels (origin bottom left).
  struct ScreenRect {
    double x0, y0, x1, y1;
    Rgb fill;
    double fill_opacity;  // 0: outline only
    Rgb edge;
    double edge_px;  // 0: no outline
  };
  std::vector<ScreenRect> keys;  // legend and colour bar, drawn over the figure
  double axes_width_px = 1;
  double line_width_px = 3, ball_width_px = 1;  // set per frame by the scene
  double point_scale = 1;                       // multiplies Dot::radius_px
};

class VectorOverlay : public vtkProp {
 public:
  static VectorOverlay* New();
  vtkTypeMacro(VectorOverlay, vtkProp);

  VectorGeometry geometry;

  int RenderOverlay(vtkViewport* viewport) override;

  // True while the GL2PS exporter renders (background or capture pass).
  static bool exporting();

 protected:
  VectorOverlay() = default;
  ~VectorOverlay() override = default;

 private:
  VectorOverlay(const VectorOverlay&) = delete;
  void operator=(const VectorOverlay&) = delete;
};

}  // namespace rotavg::render::detail
