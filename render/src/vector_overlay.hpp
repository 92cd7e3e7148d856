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

// What the figure's parts hand to the overlay (ScenePart::add_vector_geometry).
struct VectorGeometry {
  struct Dot {
    Vec3 at;
    Rgb color;
    double radius_px;     // on screen, unless radius_world > 0
    double radius_world;  // > 0: a marker, its world radius seen at its depth
    bool outline;
  };
  struct Line {
    Vec3 a, b;
    Rgb color;
    double width_px;
    bool behind;  // drawn under all else whatever its depth (the grid on the far faces)
  };
  // An axis-aligned rectangle in display pixels (origin bottom left).
  struct ScreenRect {
    double x0, y0, x1, y1;
    Rgb fill;
    double fill_opacity;  // 0: outline only
    Rgb edge;
    double edge_px;  // 0: no outline
  };
  std::vector<Dot> dots;
  std::vector<Line> lines;        // the figure's: the pi ball, the method axes
  std::vector<Line> axes;         // the axes box's, after `lines` where depths tie
  std::vector<ScreenRect> rects;  // the keys (legend and colour bar), over the figure
};

class VectorOverlay : public vtkProp {
 public:
  static VectorOverlay* New();
  vtkTypeMacro(VectorOverlay, vtkProp);

  VectorGeometry geometry;

  int RenderOverlay(vtkViewport* viewport) override;

  // True while the GL2PS exporter renders (background or capture pass).
  static bool exporting();
  // True in the exporter's capture pass, the one this prop draws in.
  static bool capturing();

 protected:
  VectorOverlay() = default;
  ~VectorOverlay() override = default;

 private:
  VectorOverlay(const VectorOverlay&) = delete;
  void operator=(const VectorOverlay&) = delete;
};

}  // namespace rotavg::render::detail
