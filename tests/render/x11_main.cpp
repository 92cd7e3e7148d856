// Test main for the x11 backend tests (run under xvfb-run). The OSMesa backend
// is installed too, for the cross-check against the headless render.
#include <gtest/gtest.h>

#include "rotavg/render/osmesa.hpp"

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  rotavg::render::install_osmesa_backend();
  return RUN_ALL_TESTS();
}
