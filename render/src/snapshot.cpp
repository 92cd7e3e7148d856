// Headless rendering of a Scene: a clone of the scene is put into a window of
// its own (OSMesa context or off-screen X window), rendered once, read back or
// exported, and written through io::OutputFile.
#include "rotavg/render/snapshot.hpp"

#include <cstdlib>
#include <memory>
#include <stdexcept>
#include <string>

#include "export_internals.hpp"
#include "offscreen_window.hpp"
#include "rotavg/core/io/output_file.hpp"
#include "rotavg/render/offscreen_context.hpp"
#include "vtk_errors.hpp"
#include "x11_probe.hpp"

namespace rotavg::render {

Backend parse_backend(std::string_view name) {
  if (name == "osmesa") return Backend::osmesa;
  if (name == "x11") return Backend::x11;
  throw std::invalid_argument("unknown backend '" + std::string(name) +
                              "' (expected osmesa or x11)");
}

FigureFormat parse_figure_format(std::string_view name) {
  if (name == "png") return FigureFormat::png;
  if (name == "svg") return FigureFormat::svg;
  if (name == "pdf") return FigureFormat::pdf;
  if (name == "eps") return FigureFormat::eps;
  throw std::invalid_argument("unknown figure format '" + std::string(name) +
                              "' (expected png, svg, pdf or eps)");
}

const char* extension(FigureFormat format) {
  switch (format) {
    case FigureFormat::png:
      return "png";
    case FigureFormat::svg:
      return "svg";
    case FigureFormat::pdf:
      return "pdf";
    case FigureFormat::eps:
      return "eps";
  }
  return "png";
}

void check_backend(Backend backend) {
  if (backend == Backend::osmesa) {
    if (!offscreen_context_factory())
      throw std::runtime_error(
          "the osmesa backend is not available in this program (it must link "
          "rotavg::render_osmesa and call install_osmesa_backend())");
    return;
  }
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
    throw std::runtime_error(
        "the x11 backend needs a display and DISPLAY is not set (use --backend osmesa, or "
        "run under xvfb-run)");
  if (!detail::x11_display_opens())
    throw std::runtime_error("the x11 backend cannot connect to the X server at DISPLAY=" +
                             std::string(display) + " (use --backend osmesa)");
}

namespace {

// A scene clone rendered once in a window of the chosen backend; the clone
// leaves the window before the window goes.
class Frame {
 public:
  Frame(const Scene& scene, int width, int height, Backend backend)
      : window_(width, height, backend), scene_(scene.clone()) {
    scene_->add_to(window_.window());
    window_.window()->Render();
  }
  ~Frame() { scene_->remove_from(window_.window()); }
  Frame(const Frame&) = delete;
  Frame& operator=(const Frame&) = delete;

  detail::OffscreenWindow& window() { return window_; }

 private:
  detail::OffscreenWindow window_;
  std::unique_ptr<Scene> scene_;
};

}  // namespace

Image detail::render_export_background(const Scene& scene, int width, int height, Backend backend) {
  detail::VtkErrorsThrow errors;
  Frame frame(scene, width, height, backend);
  Image image = detail::to_image(frame.window().background_pixels(), width, height);
  errors.check();
  return image;
}

Image render_image(const Scene& scene, int width, int height, Backend backend) {
  detail::VtkErrorsThrow errors;
  Frame frame(scene, width, height, backend);
  Image image = detail::to_image(frame.window().pixels(), width, height);
  errors.check();
  return image;
}

void render_png(const Scene& scene, int width, int height, const std::string& path,
                Backend backend) {
  detail::check_size(width, height);
  io::OutputFile out(path, ".png");  // removes its temporary file on error
  {
    detail::VtkErrorsThrow errors;
    Frame frame(scene, width, height, backend);
    detail::write_window_png(frame.window(), out);
    errors.check();
  }
  detail::commit(out);
}

void export_figure(const Scene& scene, FigureFormat format, int width, int height,
                   const std::string& path, Backend backend) {
  if (format == FigureFormat::png) return render_png(scene, width, height, path, backend);
  detail::check_size(width, height);
  io::OutputFile out(path, std::string(".") + extension(format));
  {
    detail::VtkErrorsThrow errors;
    Frame frame(scene, width, height, backend);
    detail::write_window_vector(frame.window(), format, out);
    errors.check();
  }
  detail::commit(out);
}

}  // namespace rotavg::render
