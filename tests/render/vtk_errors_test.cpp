// VTK's errors during a render are an exception, not a print on stderr.
#include "vtk_errors.hpp"

#include <gtest/gtest.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include "rotavg/render/snapshot.hpp"

namespace rotavg::render::detail {
namespace {

void provoke_vtk_error() {
  vtkNew<vtkPNGReader> reader;
  reader->SetFileName("/nonexistent-dir/rotavg-no-such.png");
  reader->Update();
}

TEST(VtkErrors, AreThrownNotPrinted) {
  ::testing::internal::CaptureStderr();
  {
    VtkErrorsThrow errors;
    EXPECT_NO_THROW(errors.check());
    provoke_vtk_error();
    try {
      errors.check();
      ADD_FAILURE() << "no RenderError";
    } catch (const RenderError& e) {
      const std::string what = e.what();
      EXPECT_EQ(what.rfind("rendering failed: VTK: ", 0), 0u) << what;
      EXPECT_EQ(what.find("ERROR: In"), std::string::npos) << what;  // one line, no header
    }
  }
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

TEST(VtkErrors, OutsideTheScopeVtkPrintsAsBefore) {
  { VtkErrorsThrow errors; }
  ::testing::internal::CaptureStderr();
  provoke_vtk_error();
  EXPECT_NE(::testing::internal::GetCapturedStderr(), "");
}

}  // namespace
}  // namespace rotavg::render::detail
