// The simulated pendulum of test case 4 (Sharf, Wolf & Rubin 2010, Section
// 4.5) shared by its rotation set (pendulum.cpp) and its marker capture
// (pendulum_markers.cpp): the hinge, the rest pose and the five markers.
#pragma once

#include <array>

#include "rotavg/core/generators.hpp"

namespace rotavg::detail {

class PendulumRig {
 public:
  // Checks the options (std::invalid_argument) and lays out the rig.
  explicit PendulumRig(const PendulumOptions& options);

  const Vec3& axis() const { return n_; }
  // The markers at rest, lab frame, metres.
  const std::array<Vec3, 5>& rest() const { return rest_; }
  // Frame i: the swing's rotation and the exact marker positions (metres).
  Quat pose(int frame, std::array<Vec3, 5>& markers) const;
  double time(int frame) const { return frame / o_.rate_hz; }

 private:
  PendulumOptions o_;
  Vec3 n_, d0_, hinge_;
  std::array<Vec3, 5> body_, rest_;
};

}  // namespace rotavg::detail
