// GoogleTest main for the GUI tests. The QApplication is created in a global
// test environment, so listing the tests (ctest discovery) needs no display.
#include <gtest/gtest.h>

#include <QApplication>
#include <QStandardPaths>
#include <memory>

#include "rotavg/widgets/vtk_view.hpp"

namespace {
int app_argc = 1;
char app_name[] = "rotavg_widgets_tests";
char* app_argv[] = {app_name, nullptr};

class QtEnvironment : public ::testing::Environment {
 public:
  void SetUp() override {
    if (qEnvironmentVariableIsEmpty("QT_XCB_GL_INTEGRATION")) {
      qputenv("QT_XCB_GL_INTEGRATION", "xcb_glx");
    }
    // File > Open Sample's files from the source tree: the library looks for
    // them only where an install puts them (../share/rotavg/datasets).
    if (!qEnvironmentVariableIsSet("ROTAVG_DATA_DIR")) {
      qputenv("ROTAVG_DATA_DIR", ROTAVG_TEST_DATA_DIR);
    }
    // Export Figure's renderer, which an install keeps next to rotavg-gui.
    if (!qEnvironmentVariableIsSet("ROTAVG_RENDER_PROGRAM")) {
      qputenv("ROTAVG_RENDER_PROGRAM", ROTAVG_TEST_RENDER_PROGRAM);
    }
    QSurfaceFormat::setDefaultFormat(rotavg::widgets::VtkView::default_format());
    // Settings and caches of the tests stay out of the user's.
    QStandardPaths::setTestModeEnabled(true);
    app_ = std::make_unique<QApplication>(app_argc, app_argv);
    QApplication::setOrganizationName("rotavg-tests");
    QApplication::setApplicationName("rotavg-gui-tests");
  }
  void TearDown() override { app_.reset(); }

 private:
  std::unique_ptr<QApplication> app_;
};
}  // namespace

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  ::testing::AddGlobalTestEnvironment(new QtEnvironment);
  return RUN_ALL_TESTS();
}
