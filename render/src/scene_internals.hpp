// Switches of a Scene used by the vector export. Internal to rotavg::render.
#pragma once

#include "rotavg/render/scene.hpp"

namespace rotavg::render {

struct SceneInternals {
  // Hide what the vector overlay draws (points, lines, markers, ball), so a
  // raster of the rest can go under the vector paths.
  static void set_raster_without_vectors(Scene& scene, bool on);
};

}  // namespace rotavg::render
