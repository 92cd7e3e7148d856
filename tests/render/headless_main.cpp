// Test main for the headless render tests: installs the OSMesa backend first.
#include <gtest/gtest.h>

#include "rotavg/render/osmesa.hpp"

int main(int argc, char** argv) {
  ::testing::InitGoogleTest(&argc, argv);
  rotavg::render::install_osmesa_backend();
  return RUN_ALL_TESTS();
}
