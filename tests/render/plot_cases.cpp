#include "plot_cases.hpp"

#include <cmath>
#include <cstdint>

#include "rotavg/core/generators.hpp"
#include "rotavg/core/rotation.hpp"

namespace rotavg::render::testing {

PlotSeries pendulum_series(bool positive_selected) {
  PendulumOptions o;
  o.positive_only = false;
  const RotationSet set = generate_pendulum(o);
  const Vec3 axis = o.hinge_axis.normalized();
  PlotSeries s;
  for (std::size_t i = 0; i < set.size(); ++i) {
    s.x.push_back(i / o.rate_hz);  // the generator's times, as its labels give them
    s.y.push_back(twist_angle(set.rotations[i], axis) * 180.0 / M_PI);
    if (positive_selected) s.selected.push_back(s.y.back() > 0);
  }
  s.x_label = "time (s)";
  s.y_label = "angle about the hinge axis (°)";
  s.title = positive_selected ? "Pendulum: frames with a positive angle selected"
                              : "Pendulum (4000 frames at 500 Hz)";
  return s;
}

PlotSeries large_series(std::size_t n, bool half) {
  PlotSeries s;
  s.x.resize(n);
  s.y.resize(n);
  std::uint64_t state = 12345;
  const auto uniform = [&] {  // a fixed LCG: the same series everywhere
    state = state * 6364136223846793005ULL + 1442695040888963407ULL;
    return double(state >> 11) / double(1ULL << 53);
  };
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 100.0 * double(i) / double(n);
    s.x[i] = t;
    s.y[i] = 30 * std::exp(-t / 60) * std::sin(2 * M_PI * t / 12.5) + 4 * (uniform() - 0.5);
  }
  for (std::size_t k = 1; k <= 5; ++k) s.y[k * n / 6] += k % 2 ? 25 : -25;  // single samples
  if (half)
    for (std::size_t i = 0; i < n; ++i) s.selected.push_back(i < n / 2);
  s.x_label = "time (s)";
  s.y_label = "angle (°)";
  s.title = std::to_string(n) + " samples";
  return s;
}

PlotSeries small_series() {
  PlotSeries s;
  for (int i = 0; i < 40; ++i) {
    s.x.push_back(0.05 * i);
    s.y.push_back(20 * std::sin(i * 0.3));
    s.selected.push_back(i % 3 != 0);
  }
  s.x_label = "time (s)";
  s.y_label = "angle (°)";
  s.title = "40 samples, every third excluded";
  return s;
}

}  // namespace rotavg::render::testing
