// Headless rendering of a Scene: a clone of the scene is put into a window of
// its own (OSMesa context or off-screen X window), rendered once, read back or
// exported, and written atomically.
#include "rotavg/render/snapshot.hpp"

#include <unistd.h>
#include <vtkActor2D.h>
#include <vtkActor2DCollection.h>
#include <vtkGL2PSExporter.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

#include "rotavg/render/offscreen_context.hpp"
#include "scene_internals.hpp"

namespace rotavg::render {

Backend parse_backend(std::string_view name) {
  if (name == "osmesa") return Backend::osmesa;
  if (name == "x11") return Backend::x11;
  throw std::invalid_argument("unknown backend '" + std::string(name) +
                              "' (expected osmesa or x11)");
}

Format parse_format(std::string_view name) {
  if (name == "png") return Format::png;
  if (name == "svg") return Format::svg;
  if (name == "pdf") return Format::pdf;
  if (name == "eps") return Format::eps;
  throw std::invalid_argument("unknown figure format '" + std::string(name) +
                              "' (expected png, svg, pdf or eps)");
}

const char* extension(Format format) {
  switch (format) {
    case Format::png:
      return "png";
    case Format::svg:
      return "svg";
    case Format::pdf:
      return "pdf";
    case Format::eps:
      return "eps";
  }
  return "png";
}

namespace {

void check_size(int width, int height) {
  if (width < 1 || height < 1 || width > max_snapshot_size || height > max_snapshot_size)
    throw std::invalid_argument("image size " + std::to_string(width) + "x" +
                                std::to_string(height) + " is out of range (1 to " +
                                std::to_string(max_snapshot_size) + " pixels per side)");
}

// A scene clone rendered once in a window of the chosen backend. Members are
// destroyed in reverse order: window resources go while the context lives.
class Frame {
 public:
  Frame(const Scene& scene, int width, int height, Backend backend,
        bool raster_without_vectors = false)
      : scene_(scene.clone()) {
    check_size(width, height);
    SceneInternals::set_raster_without_vectors(*scene_, raster_without_vectors);
    if (backend == Backend::osmesa) {
      const auto factory = offscreen_context_factory();
      if (!factory)
        throw std::runtime_error(
            "the osmesa backend is not available in this program (it must link "
            "rotavg::render_osmesa and call install_osmesa_backend())");
      context_ = factory(width, height);
      auto window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
      window->SetOwnContext(false);
      window->SetIsCurrent(true);
      window->SetReadyForRendering(true);
      window->SetMultiSamples(0);
      window->SetSize(width, height);
      if (!window->InitializeFromCurrentContext())
        throw std::runtime_error("osmesa: VTK could not initialise OpenGL in the OSMesa context");
      window_ = window;
    } else {
      const char* display = std::getenv("DISPLAY");
      if (!display || !*display)
        throw std::runtime_error(
            "the x11 backend needs a display and DISPLAY is not set (use --backend osmesa, or "
            "run under xvfb-run)");
      window_ = vtkSmartPointer<vtkRenderWindow>::New();
      window_->SetOffScreenRendering(1);
      window_->SetMultiSamples(0);
      window_->SetSize(width, height);
    }
    window_->SetAlphaBitPlanes(0);
    window_->AddRenderer(scene_->renderer());
    window_->Render();
  }
  ~Frame() {
    window_->RemoveRenderer(scene_->renderer());
    window_->Finalize();
    window_ = nullptr;
  }
  Frame(const Frame&) = delete;
  Frame& operator=(const Frame&) = delete;

  vtkRenderWindow* window() { return window_; }
  // Hides the 2-D overlays (text, legend, colour bar) and renders again.
  void hide_overlays() {
    vtkActor2DCollection* overlays = scene_->renderer()->GetActors2D();
    overlays->InitTraversal();
    while (vtkActor2D* a = overlays->GetNextActor2D()) a->VisibilityOff();
    window_->Render();
  }
  vtkSmartPointer<vtkImageData> pixels() {
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window_);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->ShouldRerenderOff();
    grab->Update();
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->DeepCopy(grab->GetOutput());
    return image;
  }

 private:
  std::unique_ptr<Scene> scene_;
  std::unique_ptr<OffscreenContext> context_;
  vtkSmartPointer<vtkRenderWindow> window_;
};

std::string directory_of(const std::string& path) {
  const auto slash = path.find_last_of('/');
  return slash == std::string::npos ? std::string(".") : path.substr(0, slash + 1);
}

// A temporary name next to `path`, created (and so known to be writable).
std::string reserve_temp(const std::string& path, const char* ext) {
  static std::atomic<unsigned> counter{0};
  const auto slash = path.find_last_of('/');
  const std::string base = slash == std::string::npos ? path : path.substr(slash + 1);
  const std::string dir = slash == std::string::npos ? std::string() : path.substr(0, slash + 1);
  if (base.empty()) throw std::runtime_error("cannot write '" + path + "': not a file name");
  const std::string prefix =
      dir + "." + base + ".tmp" + std::to_string(::getpid()) + "-" + std::to_string(counter++);
  const std::string temp = prefix + "." + ext;
  std::ofstream probe(temp, std::ios::binary | std::ios::trunc);
  if (!probe)
    throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno) +
                             " (directory " + directory_of(path) + ")");
  probe.close();
  return prefix;
}

void commit(const std::string& temp, const std::string& path) {
  std::ifstream check(temp, std::ios::binary | std::ios::ate);
  if (!check || check.tellg() <= 0) {
    std::remove(temp.c_str());
    throw std::runtime_error("cannot write '" + path + "': the exporter produced no output");
  }
  if (std::rename(temp.c_str(), path.c_str()) != 0) {
    const int err = errno;
    std::remove(temp.c_str());
    throw std::runtime_error("cannot write '" + path + "': " + std::strerror(err));
  }
}

std::string base64(const unsigned char* data, std::size_t n) {
  static const char* digits = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((n + 2) / 3 * 4);
  for (std::size_t i = 0; i < n; i += 3) {
    const unsigned v = (unsigned(data[i]) << 16) | (i + 1 < n ? unsigned(data[i + 1]) << 8 : 0u) |
                       (i + 2 < n ? unsigned(data[i + 2]) : 0u);
    out += digits[(v >> 18) & 63];
    out += digits[(v >> 12) & 63];
    out += i + 1 < n ? digits[(v >> 6) & 63] : '=';
    out += i + 2 < n ? digits[v & 63] : '=';
  }
  return out;
}

// GL2PS here cannot embed images in SVG (built without PNG support), so the
// raster part (the axes box and its labels) goes in as an embedded PNG under
// the vector paths and text.
void embed_3d_raster(const Scene& scene, int width, int height, Backend backend,
                     const std::string& svg_path) {
  Frame frame(scene, width, height, backend, /*raster_without_vectors=*/true);
  frame.hide_overlays();
  vtkNew<vtkPNGWriter> writer;
  writer->WriteToMemoryOn();
  writer->SetInputData(frame.pixels());
  writer->Write();
  vtkUnsignedCharArray* png = writer->GetResult();
  std::ifstream in(svg_path, std::ios::binary);
  std::string svg((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  in.close();
  const auto at = svg.find("<g>");
  if (!png || at == std::string::npos) return;
  const std::string image =
      "<image x=\"0\" y=\"0\" width=\"" + std::to_string(width) + "\" height=\"" +
      std::to_string(height) + "\" xlink:href=\"data:image/png;base64," +
      base64(png->GetPointer(0), std::size_t(png->GetNumberOfValues())) + "\"/>\n";
  svg.insert(at + 3, "\n" + image);
  std::ofstream out(svg_path, std::ios::binary | std::ios::trunc);
  out << svg;
  if (!out) throw std::runtime_error("cannot write '" + svg_path + "'");
}

}  // namespace

Image render_image(const Scene& scene, int width, int height, Backend backend) {
  Frame frame(scene, width, height, backend);
  auto data = frame.pixels();
  Image image;
  image.width = width;
  image.height = height;
  image.rgb.resize(std::size_t(width) * height * 3);
  const auto* src = static_cast<const unsigned char*>(data->GetScalarPointer());
  const std::size_t row = std::size_t(width) * 3;
  for (int y = 0; y < height; ++y)  // VTK rows run bottom to top
    std::memcpy(image.rgb.data() + row * y, src + row * (height - 1 - y), row);
  return image;
}

void render_png(const Scene& scene, int width, int height, const std::string& path,
                Backend backend) {
  check_size(width, height);
  const std::string temp = reserve_temp(path, "png") + ".png";
  try {
    Frame frame(scene, width, height, backend);
    vtkNew<vtkPNGWriter> writer;
    writer->SetCompressionLevel(3);
    writer->SetFileName(temp.c_str());
    writer->SetInputData(frame.pixels());
    writer->Write();
    if (writer->GetErrorCode() != 0) throw std::runtime_error("cannot write '" + path + "'");
  } catch (...) {
    std::remove(temp.c_str());
    throw;
  }
  commit(temp, path);
}

void export_vector(const Scene& scene, Format format, int width, int height,
                   const std::string& path, Backend backend) {
  if (format == Format::png) return render_png(scene, width, height, path, backend);
  check_size(width, height);
  const std::string prefix = reserve_temp(path, extension(format));
  const std::string temp = prefix + "." + extension(format);
  try {
    Frame frame(scene, width, height, backend);
    auto exporter = vtkSmartPointer<vtkGL2PSExporter>::New();
    exporter->SetRenderWindow(frame.window());
    if (format == Format::svg) exporter->SetFileFormatToSVG();
    if (format == Format::pdf) exporter->SetFileFormatToPDF();
    if (format == Format::eps) exporter->SetFileFormatToEPS();
    exporter->SetFilePrefix(prefix.c_str());
    exporter->CompressOff();
    exporter->DrawBackgroundOn();
    exporter->TextAsPathOff();
    exporter->Write3DPropsAsRasterImageOff();  // the vector overlay draws the 3-D figure
    exporter->SetSortToSimple();
    exporter->Write();
    if (format == Format::svg) embed_3d_raster(scene, width, height, backend, temp);
  } catch (...) {
    std::remove(temp.c_str());
    throw;
  }
  commit(temp, path);
}

}  // namespace rotavg::render
