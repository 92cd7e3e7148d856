// The named views of the scene. Internal to rotavg::render.
#pragma once

#include <string_view>

#include "rotavg/core/rotation.hpp"

namespace rotavg::render::detail {

struct ViewDirection {
  Vec3 towards_camera;  // unit, from the focal point to the camera
  Vec3 up;
};

// Throws std::invalid_argument for an unknown name.
ViewDirection view_direction(std::string_view name);

}  // namespace rotavg::render::detail
