// One piece of the figure (the ball, the axes box, the cloud, the averages,
// the legend, the colour bar, a block of text) and the life cycle that Scene
// drives for every piece in one loop. A piece draws its raster props and, for
// vector export, the same shapes as paths: both come from the one object, so
// what a vector figure shows cannot drift from what the window shows. A new
// piece of the figure is one more class of this kind. Internal to
// rotavg::render.
#pragma once

#include <vector>

#include "rotavg/core/rotation.hpp"
#include "vector_overlay.hpp"

class vtkProp;
class vtkRenderer;
class vtkTextActor;

namespace rotavg::render::detail {

// The sizes of one frame, the same for every part.
struct FrameMetrics {
  int width = 0, height = 0;  // the renderer's size in pixels
  double unit = 1;            // the figure's scale: min(width * 3 / 4, height), at least 1
  double line_px = 2;         // width of the figure's lines (the method axes)
  double point_scale = 1;     // points keep their size up to window-sized views, then grow
  // The window's DPI / 72: VTK draws a font size of F as F * text_ratio pixels (the
  // window's device pixel ratio: 2 at QT_SCALE_FACTOR=2; 1 in exported figures).
  double text_ratio = 1;

  // Text of `fraction` of the unit, in pixels (at least 9 logical pixels: 9 * text_ratio).
  int font_px(double fraction) const;
  // The font size that VTK draws `px` pixels tall (what SetFontSize takes): the layout
  // counts in pixels, so lines are spaced for the text drawn at any DPI.
  int font_size(double px) const;

  static FrameMetrics of_size(int width, int height);
  static FrameMetrics of(vtkRenderer* renderer);  // its current size
};

// A rectangle on screen, display pixels (origin bottom left).
struct ScreenBox {
  double x0, y0, x1, y1;
  bool overlaps(const ScreenBox& o) const {
    return x0 < o.x1 && o.x0 < x1 && y0 < o.y1 && o.y0 < y1;
  }
};

// World length of one pixel at `at` in the renderer's current view: fixed in
// a parallel projection, growing with depth in a perspective one.
double world_per_pixel(vtkRenderer* renderer, const FrameMetrics& metrics, const Vec3& at);

// Where text actor `t` covers the screen (its bounding box is relative to its position).
ScreenBox text_box(vtkTextActor* t, vtkRenderer* renderer);

class ScenePart {
 public:
  virtual ~ScenePart() = default;

  // Every prop of the part, added to the renderer once, in this order.
  virtual std::vector<vtkProp*> props() const = 0;

  // Sizes and places the props for this frame: called before each render,
  // after the camera is set (a part may lay itself out for the view).
  virtual void layout(vtkRenderer* renderer, const FrameMetrics& metrics) = 0;

  // Shows or hides what the part draws in the raster only: off while GL2PS
  // exports, where add_vector_geometry's paths (or GL2PS's own text) stand for
  // it and the raster under them must not have it too.
  virtual void set_raster_visible(bool on) = 0;

  // The part's shapes as of its last layout, for the vector overlay.
  virtual void add_vector_geometry(VectorGeometry& out) const = 0;

  // Drawn over the rest of the figure whatever its depth (the scene's front
  // layer): the averages, which a dense cloud would bury.
  virtual bool in_front() const { return false; }

  // Where the part's keys and text sit after its layout, for others to leave
  // clear (the title, the note, the legend, the colour bar).
  virtual void add_footprint(vtkRenderer*, std::vector<ScreenBox>&) const {}
  // Hides what of the part would cover those (the axes' labels, as the view turns).
  virtual void keep_clear(vtkRenderer*, const std::vector<ScreenBox>&) {}

  ScenePart() = default;
  ScenePart(const ScenePart&) = delete;
  ScenePart& operator=(const ScenePart&) = delete;
};

}  // namespace rotavg::render::detail
