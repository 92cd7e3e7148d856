// Test case 4 (Section 4.5) simulated as the capture: the pendulum's five
// markers frame by frame, with noise and gaps, in millimetres.
#include "parameter_checks.hpp"
#include "pendulum_rig.hpp"
#include "rotavg/core/generators.hpp"

namespace rotavg {

void validate(const PendulumMarkerOptions& options) {
  validate(options.pendulum);
  detail::ParameterChecks("pendulum-markers").within("gaps", options.gap_fraction, 0.0, 1.0, "");
}

MarkerTrajectories generate_pendulum_markers(const PendulumMarkerOptions& options) {
  validate(options);
  const PendulumOptions& o = options.pendulum;
  const detail::PendulumRig rig(o);
  NormalSampler noise(o.seed);
  NormalSampler gaps(o.seed ^ 0x9E3779B97F4A7C15ULL);  // a stream of its own for the gaps
  MarkerTrajectories out;
  out.labels = {"M1", "M2", "M3", "M4", "M5"};
  out.frames = static_cast<std::size_t>(o.frames);
  out.rate_hz = o.rate_hz;
  out.units = "mm";
  out.positions.reserve(out.frames * 5);
  out.visible.reserve(out.frames * 5);
  std::array<Vec3, 5> exact;
  for (int i = 0; i < o.frames; ++i) {
    rig.pose(i, exact);
    int missing = -1;
    if (gaps.uniform() < options.gap_fraction) missing = static_cast<int>(gaps.uniform() * 5.0);
    for (int k = 0; k < 5; ++k) {
      const Vec3 p = 1000.0 * (exact[k] + noise.vec3(o.marker_noise_m));
      out.positions.push_back(k == missing ? Vec3::Zero() : p);
      out.visible.push_back(k == missing ? 0 : 1);
    }
    out.time.push_back(rig.time(i));
  }
  check_generated(out, "pendulum-markers");
  return out;
}

}  // namespace rotavg
