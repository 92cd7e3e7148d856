// Test case 4 (Section 4.5) simulated: marker-based pose of a pendulum mass.
#include <cmath>
#include <cstdio>

#include "parameter_checks.hpp"
#include "pendulum_rig.hpp"
#include "rotavg/core/angles.hpp"
#include "rotavg/core/generators.hpp"

namespace rotavg {

void validate(const PendulumOptions& o) {
  const detail::ParameterChecks check("pendulum");
  check.count("frames", o.frames);
  check.within("rate", o.rate_hz, kMinFrameRate, kMaxFrameRate, "Hz");
  check.vec("axis", o.hinge_axis, kMaxGeneratorAngle, kMinAxisLength, "");
  check.angle("amplitude", o.amplitude_rad);
  check.angle("offset", o.offset_rad);
  check.within("frequency", o.frequency_hz, 0.0, kMaxGeneratorFrequency, "Hz");
  check.angle("phase", o.phase_rad);
  check.within("decay", o.decay_time_s, 0.0, kMaxDecayTime, "s", true);
  check.within("rod-length", o.rod_length_m, 0.0, kMaxGeneratorLength, "m", true);
  check.within("spring-amplitude", o.spring_amplitude_m, 0.0, kMaxGeneratorLength, "m");
  check.within("spring-frequency", o.spring_frequency_hz, 0.0, kMaxGeneratorFrequency, "Hz");
  check.within("noise", o.marker_noise_m, 0.0, kMaxGeneratorLength, "m");
}

namespace detail {

PendulumRig::PendulumRig(const PendulumOptions& o) : o_(o) {
  validate(o);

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
  check_generated(set, "pendulum");
  return set;
}

PendulumOptions pendulum_full_options() {
  PendulumOptions o;
  o.positive_only = false;
  return o;
}

}  // namespace rotavg
