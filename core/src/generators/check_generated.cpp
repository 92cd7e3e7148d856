// The last check of every generator: a generated set is finite (and its
// quaternions unit) before anything can write it.
#include <cmath>
#include <stdexcept>
#include <string>

#include "rotavg/core/generators.hpp"

namespace rotavg {
namespace {

[[noreturn]] void not_finite(const std::string& generator, const char* what, std::size_t i) {
  throw std::runtime_error(generator + ": generated a non-finite or non-unit " + what +
                           " at sample " + std::to_string(i + 1) + "; nothing written");
}

}  // namespace

void check_generated(const RotationSet& set, const std::string& generator) {
  for (std::size_t i = 0; i < set.rotations.size(); ++i) {
    const Quat& q = set.rotations[i];
    // 1e-9: far above the rounding of a normalised quaternion, far below any real defect.
    if (!q.coeffs().allFinite() || !(std::abs(q.norm() - 1.0) <= 1e-9))
      not_finite(generator, "rotation", i);
  }
  for (std::size_t i = 0; i < set.weights.size(); ++i)
    if (!std::isfinite(set.weights[i])) not_finite(generator, "weight", i);
  for (std::size_t i = 0; i < set.times.size(); ++i)
    if (!std::isfinite(set.times[i])) not_finite(generator, "time", i);
}

void check_generated(const MarkerTrajectories& capture, const std::string& generator) {
  const std::size_t markers = capture.markers();
  for (std::size_t i = 0; i < capture.positions.size(); ++i)
    if (capture.visible[i] && !capture.positions[i].allFinite())
      not_finite(generator, "marker position", markers ? i / markers : i);
  for (std::size_t i = 0; i < capture.time.size(); ++i)
    if (!std::isfinite(capture.time[i])) not_finite(generator, "time", i);
}

}  // namespace rotavg
