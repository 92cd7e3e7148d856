// Test case 4 (Section 4.5) simulated: marker-based pose of a pendulum mass.
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "pendulum_rig.hpp"
#include "rotavg/core/angles.hpp"
#include "rotavg/core/generators.hpp"

namespace rotavg {
namespace detail {
namespace {

void check(bool ok, const char* what) {
  if (!ok) throw std::invalid_argument(std::string("pendulum: ") + what);
}

}  // namespace

PendulumRig::PendulumRig(const PendulumOptions& o) : o_(o) {
  check(o.frames >= 1, "frames must be at least 1");
  check(std::isfinite(o.rate_hz) && o.rate_hz > 0.0, "rate must be positive");
  check(o.hinge_axis.allFinite() && o.hinge_axis.norm() > 0.0, "hinge axis must be non-zero");
  check(std::isfinite(o.amplitude_rad) && std::isfinite(o.offset_rad) &&
            std::isfinite(o.frequency_hz) && std::isfinite(o.phase_rad),
        "swing parameters must be finite");
  check(std::isfinite(o.decay_time_s) && o.decay_time_s > 0.0, "decay time must be positive");
  check(std::isfinite(o.rod_length_m) && o.rod_length_m > 0.0, "rod length must be positive");
  check(std::isfinite(o.spring_amplitude_m) && std::isfinite(o.spring_frequency_hz),
        "spring parameters must be finite");
  check(std::isfinite(o.marker_noise_m) && o.marker_noise_m >= 0.0,
        "marker noise must be finite and non-negative");

  // Frame of the rod at rest: hanging "down" (-z) as far as the hinge allows.
  n_ = o.hinge_axis.normalized();
  Vec3 down = -Vec3::UnitZ() + n_.z() * n_;
  if (down.norm() < 1e-6) down = -Vec3::UnitX() + n_.x() * n_;
  d0_ = down.normalized();
  const Vec3 w = n_.cross(d0_);
  hinge_ = Vec3(0.1, 0.2, 1.2);  // lab coordinates, metres

  // Five non-coplanar markers around the mass centre, metres in (d0, n, w).
  const double layout[5][3] = {{0.075, 0.06, 0.03},
                               {-0.075, 0.06, -0.015},
                               {0.045, -0.075, 0.045},
                               {-0.06, -0.045, -0.045},
                               {0.0, 0.015, 0.09}};
  for (int k = 0; k < 5; ++k) {
    body_[k] = layout[k][0] * d0_ + layout[k][1] * n_ + layout[k][2] * w;
    rest_[k] = hinge_ + o.rod_length_m * d0_ + body_[k];  // rest pose
  }
}

Quat PendulumRig::pose(int frame, std::array<Vec3, 5>& markers) const {
  const double t = time(frame);
  const double angle = o_.offset_rad + o_.amplitude_rad * std::exp(-t / o_.decay_time_s) *
                                           std::cos(2.0 * kPi * o_.frequency_hz * t + o_.phase_rad);
  const double r =
      o_.rod_length_m + o_.spring_amplitude_m * std::sin(2.0 * kPi * o_.spring_frequency_hz * t);
  const Quat rot = quat_from_rotvec(angle * n_);
  const Vec3 centre = hinge_ + r * (rot * d0_);
  for (int k = 0; k < 5; ++k) markers[k] = centre + rot * body_[k];
  return rot;
}

}  // namespace detail

RotationSet generate_pendulum(const PendulumOptions& o) {
  const detail::PendulumRig rig(o);
  const std::vector<Vec3> reference(rig.rest().begin(), rig.rest().end());
  std::vector<Vec3> measured(5);
  std::array<Vec3, 5> exact;
  NormalSampler normal(o.seed);
  RotationSet set;
  set.rotations.reserve(o.frames);
  set.labels.reserve(o.frames);
  set.times.reserve(o.frames);
  for (int i = 0; i < o.frames; ++i) {
    rig.pose(i, exact);
    for (int k = 0; k < 5; ++k) measured[k] = exact[k] + normal.vec3(o.marker_noise_m);
    const Quat fit = fit_rigid_rotation(reference, measured);
    // The paper keeps the right half of the cloud: positive angle about the axis.
    if (o.positive_only && rotvec_from_quat(fit).dot(rig.axis()) <= 0.0) continue;
    set.rotations.push_back(fit);
    set.times.push_back(rig.time(i));  // seconds: frame / rate
    char label[32];
    std::snprintf(label, sizeof label, "%.9g", rig.time(i));
    set.labels.emplace_back(label);
  }
  return set;
}

PendulumOptions pendulum_full_options() {
  PendulumOptions o;
  o.positive_only = false;
  return o;
}

}  // namespace rotavg
