#include "vtk_errors.hpp"

#include <vtkLogger.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>

#include <cstdio>

#include "rotavg/render/snapshot.hpp"

namespace rotavg::render::detail {
namespace {

// A VTK message without its "ERROR: In file, line N" header.
std::string last_line(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
  const auto line = text.find_last_of('\n');
  return line == std::string::npos ? text : text.substr(line + 1);
}

}  // namespace

class VtkErrorCapture : public vtkOutputWindow {
 public:
  static VtkErrorCapture* New();
  vtkTypeMacro(VtkErrorCapture, vtkOutputWindow);
  void DisplayErrorText(const char* text) override {
    if (first_error_.empty() && text) first_error_ = last_line(text);
  }
  void DisplayWarningText(const char* text) override { warn(text); }
  void DisplayGenericWarningText(const char* text) override { warn(text); }
  void DisplayText(const char* text) override {
    if (previous_) previous_->DisplayText(text);
  }
  void DisplayDebugText(const char* text) override {
    if (previous_) previous_->DisplayDebugText(text);
  }
  vtkSmartPointer<vtkOutputWindow> previous_;
  std::string first_error_;

 protected:
  static void warn(const char* text) {
    if (text) std::fprintf(stderr, "rotavg: VTK warning: %s\n", last_line(text).c_str());
  }
  VtkErrorCapture() = default;
  ~VtkErrorCapture() override = default;
};
vtkStandardNewMacro(VtkErrorCapture);

VtkErrorsThrow::VtkErrorsThrow()
    : capture_(vtkSmartPointer<VtkErrorCapture>::New()),
      verbosity_(int(vtkLogger::GetCurrentVerbosityCutoff())) {
  capture_->previous_ = vtkOutputWindow::GetInstance();
  vtkOutputWindow::SetInstance(capture_);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);  // it would print errors too
}

VtkErrorsThrow::~VtkErrorsThrow() {
  vtkLogger::SetStderrVerbosity(vtkLogger::Verbosity(verbosity_));
  vtkOutputWindow::SetInstance(capture_->previous_);
}

void VtkErrorsThrow::check() const {
  if (!capture_->first_error_.empty())
    throw RenderError("rendering failed: VTK: " + capture_->first_error_);
}

}  // namespace rotavg::render::detail
