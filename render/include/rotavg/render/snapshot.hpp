// Headless output of a Scene: PNG (any size up to max_snapshot_size per side)
// and vector figures (SVG, PDF, EPS through VTK's GL2PS exporter). The scene is
// cloned into a window of its own, so a scene shown in the GUI is untouched.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "rotavg/render/scene.hpp"

namespace rotavg::render {

enum class Backend {
  osmesa,  // no display; the process must call install_osmesa_backend() (osmesa.hpp)
  x11,     // off screen through the normal VTK X window; needs DISPLAY
};
enum class Format { png, svg, pdf, eps };

// Throw std::invalid_argument for an unknown name.
Backend parse_backend(std::string_view name);
Format parse_format(std::string_view name);
const char* extension(Format format);  // "png", "svg", ...

inline constexpr int max_snapshot_size = 8192;  // pixels per side

// RGB pixels, top row first.
struct Image {
  int width = 0, height = 0;
  std::vector<unsigned char> rgb;  // width * height * 3
};

// Throws std::invalid_argument for a size outside [1, max_snapshot_size],
// std::runtime_error when the backend is unavailable.
Image render_image(const Scene& scene, int width, int height, Backend backend = Backend::osmesa);

// Renders and writes `path` atomically (a temporary file in the same
// directory, renamed at the end): on any error no file is left behind.
// Throws std::runtime_error for a file that cannot be written.
void render_png(const Scene& scene, int width, int height, const std::string& path,
                Backend backend = Backend::osmesa);
// Vector figure: points and lines as vectors, text as text. `width` x `height`
// is the page in points (the view's aspect).
void export_vector(const Scene& scene, Format format, int width, int height,
                   const std::string& path, Backend backend = Backend::osmesa);

}  // namespace rotavg::render
