// A unit vector as the command's tables print it: "[ 0.06150, -0.99330, -0.09750]",
// fixed width, so the columns line up.
#pragma once

#include <cstdio>
#include <string>

#include "rotavg/core/rotation.hpp"

namespace rotavg::cli {

inline std::string vector_text(const Vec3& v) {
  char text[64];
  std::snprintf(text, sizeof text, "[%8.5f, %8.5f, %8.5f]", v.x(), v.y(), v.z());
  return text;
}

}  // namespace rotavg::cli
