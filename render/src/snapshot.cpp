// Headless rendering of a Scene: a clone of the scene is put into a window of
// its own (OSMesa context or off-screen X window), rendered once, read back or
// exported, and written through io::OutputFile.
#include "rotavg/render/snapshot.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <vtkGL2PSExporter.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageData.h>
#include <vtkImageShiftScale.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLGL2PSExporter.h>
#include <vtkOpenGLGL2PSHelper.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>

#include "creation_date.hpp"
#include "export_internals.hpp"
#include "rotavg/core/io/output_file.hpp"
#include "rotavg/render/offscreen_context.hpp"
#include "vector_fixups.hpp"
#include "vector_text.hpp"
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

void check_size(int width, int height) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (width < min_snapshot_size || height < min_snapshot_size || width > max_snapshot_size ||
      height > max_snapshot_size)
    throw std::invalid_argument("image size " + size + " is out of range (" +
                                std::to_string(min_snapshot_size) + " to " +
                                std::to_string(max_snapshot_size) + " pixels per side)");
  if (long(width) * long(height) > max_snapshot_pixels)
    throw std::invalid_argument("image size " + size + " has more than " +
                                std::to_string(max_snapshot_pixels) + " pixels (4096x4096) in all");
}

// The GL2PS exporter's background pass on its own (it is protected there).
class BackgroundPass : public vtkOpenGLGL2PSExporter {
 public:
  static BackgroundPass* New();
  vtkTypeMacro(BackgroundPass, vtkOpenGLGL2PSExporter);
  vtkSmartPointer<vtkImageData> grab() {
    auto helper = vtkSmartPointer<vtkOpenGLGL2PSHelper>::New();
    vtkOpenGLGL2PSHelper::SetInstance(helper);
    vtkNew<vtkImageData> floats;  // RGB in [0, 1]
    RasterizeBackground(floats);
    vtkOpenGLGL2PSHelper::SetInstance(nullptr);
    vtkNew<vtkImageShiftScale> bytes;
    bytes->SetInputData(floats);
    bytes->SetShift(0.5 / 255.0);  // round, not truncate, back to bytes
    bytes->SetScale(255.0);
    bytes->SetOutputScalarTypeToUnsignedChar();
    bytes->ClampOverflowOn();
    bytes->Update();
    auto out = vtkSmartPointer<vtkImageData>::New();
    out->DeepCopy(bytes->GetOutput());
    return out;
  }

 protected:
  BackgroundPass() = default;
  ~BackgroundPass() override = default;
};
vtkStandardNewMacro(BackgroundPass);

// A scene clone rendered once in a window of the chosen backend. Members are
// destroyed in reverse order: window resources go while the context lives.
class Frame {
 public:
  Frame(const Scene& scene, int width, int height, Backend backend) : scene_(scene.clone()) {
    check_size(width, height);
    check_backend(backend);
    if (backend == Backend::osmesa) {
      context_ = offscreen_context_factory()(width, height);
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
      window_ = vtkSmartPointer<vtkRenderWindow>::New();
      window_->SetOffScreenRendering(1);
      window_->SetMultiSamples(0);
      window_->SetSize(width, height);
    }
    window_->SetAlphaBitPlanes(0);
    scene_->add_to(window_);
    window_->Render();
  }
  ~Frame() {
    scene_->remove_from(window_);
    window_->Finalize();
    window_ = nullptr;
  }
  Frame(const Frame&) = delete;
  Frame& operator=(const Frame&) = delete;

  vtkRenderWindow* window() { return window_; }
  // What the GL2PS exporter puts under the vectors: the scene rendered in
  // GL2PS's background state (the vector overlay's props and all text stay
  // out of it), grabbed through the exporter's own background pass.
  vtkSmartPointer<vtkImageData> background_pixels() {
    vtkNew<BackgroundPass> pass;
    pass->SetRenderWindow(window_);
    return pass->grab();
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

// Moves a finished figure into place, unless the exporter wrote nothing.
void commit(io::OutputFile& out) {
  struct stat st {};
  if (::stat(out.temp_path().c_str(), &st) != 0 || st.st_size <= 0)
    throw io::OutputError(out.path() + ": the exporter produced no output");
  out.commit();
}

std::string png_bytes(vtkImageData* image) {
  vtkNew<vtkPNGWriter> writer;
  writer->WriteToMemoryOn();
  writer->SetInputData(image);
  writer->Write();
  vtkUnsignedCharArray* png = writer->GetResult();
  if (!png) return {};
  return std::string(reinterpret_cast<const char*>(png->GetPointer(0)),
                     std::size_t(png->GetNumberOfValues()));
}

// Points file descriptor 2 at /dev/null for its lifetime.
class StderrSilenced {
 public:
  StderrSilenced() : saved_(dup(2)) {
    const int null = open("/dev/null", O_WRONLY);
    if (null >= 0) {
      dup2(null, 2);
      close(null);
    }
  }
  ~StderrSilenced() {
    if (saved_ >= 0) {
      dup2(saved_, 2);
      close(saved_);
    }
  }
  StderrSilenced(const StderrSilenced&) = delete;
  StderrSilenced& operator=(const StderrSilenced&) = delete;

 private:
  int saved_;
};

Image to_image(vtkImageData* data, int width, int height) {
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

}  // namespace

Image detail::render_export_background(const Scene& scene, int width, int height, Backend backend) {
  detail::VtkErrorsThrow errors;
  Frame frame(scene, width, height, backend);
  Image image = to_image(frame.background_pixels(), width, height);
  errors.check();
  return image;
}

Image render_image(const Scene& scene, int width, int height, Backend backend) {
  detail::VtkErrorsThrow errors;
  Frame frame(scene, width, height, backend);
  Image image = to_image(frame.pixels(), width, height);
  errors.check();
  return image;
}

void render_png(const Scene& scene, int width, int height, const std::string& path,
                Backend backend) {
  check_size(width, height);
  io::OutputFile out(path, ".png");  // removes its temporary file on error
  {
    detail::VtkErrorsThrow errors;
    Frame frame(scene, width, height, backend);
    vtkNew<vtkPNGWriter> writer;
    writer->SetCompressionLevel(3);
    writer->SetFileName(out.temp_path().c_str());
    writer->SetInputData(frame.pixels());
    writer->Write();
    if (writer->GetErrorCode() != 0) throw io::OutputError(path + ": writing the PNG failed");
    errors.check();
  }
  commit(out);
}

void export_figure(const Scene& scene, FigureFormat format, int width, int height,
                   const std::string& path, Backend backend) {
  if (format == FigureFormat::png) return render_png(scene, width, height, path, backend);
  check_size(width, height);
  io::OutputFile out(path, std::string(".") + extension(format));
  const std::string& temp = out.temp_path();
  // GL2PS appends the extension itself.
  const std::string prefix = temp.substr(0, temp.size() - std::strlen(extension(format)) - 1);
  {
    detail::VtkErrorsThrow errors;
    Frame frame(scene, width, height, backend);
    auto exporter = vtkSmartPointer<vtkGL2PSExporter>::New();
    exporter->SetRenderWindow(frame.window());
    if (format == FigureFormat::svg) exporter->SetFileFormatToSVG();
    if (format == FigureFormat::pdf) exporter->SetFileFormatToPDF();
    if (format == FigureFormat::eps) exporter->SetFileFormatToEPS();
    exporter->SetFilePrefix(prefix.c_str());
    exporter->CompressOff();
    exporter->DrawBackgroundOn();
    exporter->TextAsPathOff();
    exporter->Write3DPropsAsRasterImageOff();  // the vector overlay draws the 3-D figure
    exporter->SetSortToSimple();
    const detail::VectorTextScope text(format == FigureFormat::pdf ? detail::TextEncoding::mac_roman
                                       : format == FigureFormat::eps
                                           ? detail::TextEncoding::standard
                                           : detail::TextEncoding::utf8);
    if (format == FigureFormat::svg) {
      // GL2PS would warn on stderr that it cannot embed the background in
      // SVG; repair_svg does that below.
      StderrSilenced quiet;
      exporter->Write();
    } else {
      exporter->Write();
    }
    if (format == FigureFormat::svg) {
      const auto background = frame.background_pixels();
      const auto* p = static_cast<const unsigned char*>(background->GetScalarPointer());
      const std::size_t n = std::size_t(width) * std::size_t(height) * 3;
      const bool solid = std::all_of(p, p + n, [&](const unsigned char& c) {
        return c == p[(&c - p) % 3];  // every pixel equals the first
      });
      detail::repair_svg(temp, solid ? std::string() : png_bytes(background), p, width, height);
    }
    if (format == FigureFormat::pdf) detail::repair_pdf(temp);
    if (const auto epoch = detail::source_date_epoch()) detail::stamp_creation_date(temp, *epoch);
    errors.check();
  }
  commit(out);
}

}  // namespace rotavg::render
