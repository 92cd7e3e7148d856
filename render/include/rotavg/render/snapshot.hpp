// Headless output of a Scene: PNG (any size up to max_snapshot_size per side)
// and vector figures (SVG, PDF, EPS through VTK's GL2PS exporter). The scene is
// cloned into a window of its own, so a scene shown in the GUI is untouched.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "rotavg/render/scene.hpp"

namespace rotavg::render {

enum class Backend {
  osmesa,  // no display; the process must call install_osmesa_backend() (osmesa.hpp)
  x11,     // off screen through the normal VTK X window; needs DISPLAY
};
enum class FigureFormat { png, svg, pdf, eps };

// VTK reported an error while rendering or exporting: no file was written.
// (VTK's errors are not printed meanwhile; this carries the first.)
class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws std::runtime_error saying why `backend` cannot render in this
// process: osmesa not installed (osmesa.hpp), DISPLAY unset, or no X server
// answering at DISPLAY (VTK itself would abort the process).
void check_backend(Backend backend);

// Throw std::invalid_argument for an unknown name.
Backend parse_backend(std::string_view name);
FigureFormat parse_figure_format(std::string_view name);
const char* extension(FigureFormat format);  // "png", "svg", ...

inline constexpr int min_snapshot_size = 16;    // pixels per side
inline constexpr int max_snapshot_size = 8192;  // pixels per side
// Pixels in all: a figure of 4096 x 4096 needs about 1.2 GB while it renders
// (the frame, its read-back and the vector export's background pass).
inline constexpr long max_snapshot_pixels = 4096L * 4096L;

// RGB pixels, top row first.
struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;  // width * height * 3
};

// Throws std::invalid_argument for a side outside [min_snapshot_size,
// max_snapshot_size] or more than max_snapshot_pixels in all,
// std::runtime_error when the backend is unavailable, RenderError when VTK
// reports an error.
Image render_image(const Scene& scene, int width, int height, Backend backend = Backend::osmesa);

// Renders and writes `path` through io::OutputFile
// (rotavg/core/io/output_file.hpp): a file atomically (a temporary file in
// the same directory, renamed at the end), a symbolic link's target, a FIFO
// or character device in place; on any error nothing is written or left
// behind. Throws io::OutputError (a std::runtime_error) for a path that
// cannot be written, std::invalid_argument for a bad size.
void render_png(const Scene& scene, int width, int height, const std::string& path,
                Backend backend = Backend::osmesa);
// A figure in `format`: PNG as render_png; SVG, PDF and EPS with points and
// lines as vectors, text as text, `width` x `height` the page in points (the
// view's aspect).
void export_figure(const Scene& scene, FigureFormat format, int width, int height,
                   const std::string& path, Backend backend = Backend::osmesa);

}  // namespace rotavg::render
