// Named views: "iso" looks from azimuth +37.5 deg (from -y towards +x),
// elevation 30 deg: MATLAB's default elevation, mirrored in azimuth so that
// axes near the x = y diagonal (test case 3's Euclidean mean) are not seen
// end-on. The others look along a coordinate axis from its + or -
// side, z up (y up when looking along z).
#include "views.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include "rotavg/core/angles.hpp"
#include "rotavg/render/scene.hpp"

namespace rotavg::render {

const std::vector<std::string>& view_names() {
  static const std::vector<std::string> names{"iso", "+x", "-x", "+y", "-y", "+z", "-z"};
  return names;
}

namespace detail {

ViewDirection view_direction(std::string_view name) {
  const Vec3 z(0, 0, 1), y(0, 1, 0);
  if (name == "iso") {
    const double az = 37.5 * kPi / 180, el = 30 * kPi / 180;
    return {Vec3(std::sin(az) * std::cos(el), -std::cos(az) * std::cos(el), std::sin(el)), z};
  }
  if (name == "+x") return {Vec3(1, 0, 0), z};
  if (name == "-x") return {Vec3(-1, 0, 0), z};
  if (name == "+y") return {Vec3(0, 1, 0), z};
  if (name == "-y") return {Vec3(0, -1, 0), z};
  if (name == "+z") return {Vec3(0, 0, 1), y};
  if (name == "-z") return {Vec3(0, 0, -1), y};
  std::string known;
  for (const auto& n : view_names()) known += (known.empty() ? "" : ", ") + n;
  throw std::invalid_argument("unknown view '" + std::string(name) + "' (expected " + known + ")");
}

}  // namespace detail
}  // namespace rotavg::render
