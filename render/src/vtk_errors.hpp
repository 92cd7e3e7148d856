// VTK's error messages as an exception while a figure is made. Internal to
// rotavg::render.
#pragma once

#include <vtkSmartPointer.h>

#include <string>

namespace rotavg::render::detail {

class VtkErrorCapture;

// For as long as it lives, VTK's errors are collected instead of printed (and
// VTK's logger is silent); warnings are printed one line each. check() throws
// the first error as a RenderError: a figure VTK could not make is an error
// and no file, not a message on stderr followed by success. Not for two
// threads at once: VTK's output window is global.
class VtkErrorsThrow {
 public:
  VtkErrorsThrow();
  ~VtkErrorsThrow();
  VtkErrorsThrow(const VtkErrorsThrow&) = delete;
  VtkErrorsThrow& operator=(const VtkErrorsThrow&) = delete;
  void check() const;

 private:
  vtkSmartPointer<VtkErrorCapture> capture_;
  int verbosity_;
};

}  // namespace rotavg::render::detail
