// The window every headless figure renders in (the 3-D scene and the 2-D
// plots alike): an OSMesa context or an off-screen X window, read back as
// pixels or written as PNG or a GL2PS vector figure. Internal to rotavg::render.
#pragma once

#include <vtkImageData.h>
#include <vtkRenderWindow.h>
#include <vtkSmartPointer.h>

#include <memory>
#include <string>

#include "rotavg/core/io/output_file.hpp"
#include "rotavg/render/offscreen_context.hpp"
#include "rotavg/render/snapshot.hpp"

namespace rotavg::render::detail {

// Throws std::invalid_argument for a side outside [min_snapshot_size,
// max_snapshot_size] or more than max_snapshot_pixels in all.
void check_size(int width, int height);

// A window of `width` x `height` on `backend` (checked first). The context
// outlives the window: members go in reverse order.
class OffscreenWindow {
 public:
  OffscreenWindow(int width, int height, Backend backend);
  ~OffscreenWindow();
  OffscreenWindow(const OffscreenWindow&) = delete;
  OffscreenWindow& operator=(const OffscreenWindow&) = delete;

  vtkRenderWindow* window() const { return window_; }
  int width() const { return width_; }
  int height() const { return height_; }
  // The last frame rendered, read back (RGB, bottom row first).
  vtkSmartPointer<vtkImageData> pixels();
  // What the GL2PS exporter puts under the vectors: the window rendered in
  // GL2PS's background state, through the exporter's own background pass.
  vtkSmartPointer<vtkImageData> background_pixels();

 private:
  int width_, height_;
  std::unique_ptr<OffscreenContext> context_;
  vtkSmartPointer<vtkRenderWindow> window_;
};

// VTK's RGB image (rows bottom to top) as an Image (top row first).
Image to_image(vtkImageData* data, int width, int height);

// Writes the window's frame as PNG into `out`'s temporary file.
void write_window_png(OffscreenWindow& window, io::OutputFile& out);

// Writes the window as an SVG, PDF or EPS figure (text as text, what the
// content hands GL2PS as paths) into `out`'s temporary file, with the repairs
// of vector_fixups.hpp. The caller opens `out` before rendering (an unwritable
// path fails first) and commits it.
void write_window_vector(OffscreenWindow& window, FigureFormat format, io::OutputFile& out);

// Moves a finished figure into place, unless the writer wrote nothing.
void commit(io::OutputFile& out);

}  // namespace rotavg::render::detail
