// The headless window and its outputs, shared by the 3-D figure (snapshot.cpp)
// and the 2-D plots (plot_output.cpp).
#include "offscreen_window.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <vtkGL2PSExporter.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkImageShiftScale.h>
#include <vtkObjectFactory.h>
#include <vtkOpenGLGL2PSExporter.h>
#include <vtkOpenGLGL2PSHelper.h>
#include <vtkPNGWriter.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "creation_date.hpp"
#include "vector_fixups.hpp"
#include "vector_text.hpp"

namespace rotavg::render::detail {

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

namespace {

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

}  // namespace

OffscreenWindow::OffscreenWindow(int width, int height, Backend backend)
    : width_(width), height_(height) {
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
}

OffscreenWindow::~OffscreenWindow() {
  window_->Finalize();
  window_ = nullptr;
}

vtkSmartPointer<vtkImageData> OffscreenWindow::background_pixels() {
  vtkNew<BackgroundPass> pass;
  pass->SetRenderWindow(window_);
  return pass->grab();
}

vtkSmartPointer<vtkImageData> OffscreenWindow::pixels() {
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

void commit(io::OutputFile& out) {
  struct stat st {};
  if (::stat(out.temp_path().c_str(), &st) != 0 || st.st_size <= 0)
    throw io::OutputError(out.path() + ": the exporter produced no output");
  out.commit();
}

void write_window_png(OffscreenWindow& window, io::OutputFile& out) {
  vtkNew<vtkPNGWriter> writer;
  writer->SetCompressionLevel(3);
  writer->SetFileName(out.temp_path().c_str());
  writer->SetInputData(window.pixels());
  writer->Write();
  if (writer->GetErrorCode() != 0) throw io::OutputError(out.path() + ": writing the PNG failed");
}

void write_window_vector(OffscreenWindow& window, FigureFormat format, io::OutputFile& out) {
  const std::string& temp = out.temp_path();
  // GL2PS appends the extension itself.
  const std::string prefix = temp.substr(0, temp.size() - std::strlen(extension(format)) - 1);
  auto exporter = vtkSmartPointer<vtkGL2PSExporter>::New();
  exporter->SetRenderWindow(window.window());
  if (format == FigureFormat::svg) exporter->SetFileFormatToSVG();
  if (format == FigureFormat::pdf) exporter->SetFileFormatToPDF();
  if (format == FigureFormat::eps) exporter->SetFileFormatToEPS();
  exporter->SetFilePrefix(prefix.c_str());
  exporter->CompressOff();
  exporter->DrawBackgroundOn();
  exporter->TextAsPathOff();
  exporter->Write3DPropsAsRasterImageOff();  // the vector overlay draws the 3-D figure
  exporter->SetSortToSimple();
  const VectorTextScope text(format == FigureFormat::pdf   ? TextEncoding::mac_roman
                             : format == FigureFormat::eps ? TextEncoding::standard
                                                           : TextEncoding::utf8);
  if (format == FigureFormat::svg) {
    // GL2PS would warn on stderr that it cannot embed the background in
    // SVG; repair_svg does that below.
    StderrSilenced quiet;
    exporter->Write();
  } else {
    exporter->Write();
  }
  if (format == FigureFormat::svg) {
    const int width = window.width(), height = window.height();
    const auto background = window.background_pixels();
    const auto* p = static_cast<const unsigned char*>(background->GetScalarPointer());
    const std::size_t n = std::size_t(width) * std::size_t(height) * 3;
    const bool solid = std::all_of(p, p + n, [&](const unsigned char& c) {
      return c == p[(&c - p) % 3];  // every pixel equals the first
    });
    repair_svg(temp, solid ? std::string() : png_bytes(background), p, width, height);
  }
  if (format == FigureFormat::pdf) repair_pdf(temp);
  if (const auto epoch = source_date_epoch()) stamp_creation_date(temp, *epoch);
}

}  // namespace rotavg::render::detail
