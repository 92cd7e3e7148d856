// The pendulum's axis (test case 4, Section 4.5): on the simulated pendulum,
// whose hinge axis is known, how far each estimate is from it, on the paper's
// positive half and on the full capture. Prints the table the README shows.
#include <gtest/gtest.h>

#include <cstdio>

#include "generators/pendulum_rig.hpp"
#include "rotavg/core/angles.hpp"
#include "rotavg/core/generators.hpp"
#include "rotavg/core/methods.hpp"

namespace rotavg {
namespace {

struct AxisErrors {
  std::vector<std::string> ids;
  std::vector<double> half_deg, full_deg;  // NaN: no axis (failed)
};

double error_deg(const MethodResult& r, const Vec3& truth) {
  const std::optional<Vec3> a = result_axis(r);
  return a ? to_degrees(line_angle(*a, truth)) : std::nan("");
}

AxisErrors measure() {
  const PendulumOptions half_options, full_options = pendulum_full_options();
  const Vec3 truth = detail::PendulumRig(half_options).axis();  // the rig's hinge, unit
  const std::vector<std::string> ids = parse_method_list("all,hinge-axis");
  const std::vector<MethodResult> half = average_all(ids, generate_pendulum(half_options));
  const std::vector<MethodResult> full = average_all(ids, generate_pendulum(full_options));
  AxisErrors out;
  for (std::size_t k = 0; k < ids.size(); ++k) {
    out.ids.push_back(ids[k]);
    out.half_deg.push_back(error_deg(half[k], truth));
    out.full_deg.push_back(error_deg(full[k], truth));
  }
  return out;
}

TEST(PendulumAxis, EachEstimatesErrorFromTheKnownHinge) {
  const AxisErrors e = measure();
  std::printf(
      "| estimate | axis error, positive half (2093 frames) | axis error, full capture "
      "(4000 frames) |\n|---|---|---|\n");
  for (std::size_t k = 0; k < e.ids.size(); ++k)
    std::printf("| `%s` | %.4f° | %.4f° |\n", e.ids[k].c_str(), e.half_deg[k], e.full_deg[k]);
  for (std::size_t k = 0; k < e.ids.size(); ++k) {
    ASSERT_TRUE(std::isfinite(e.half_deg[k])) << e.ids[k];
    ASSERT_TRUE(std::isfinite(e.full_deg[k])) << e.ids[k];
    if (e.ids[k] == "hinge-axis") {
      // The markers' 0.5 mm noise tilts each fitted frame by s ~ 0.0031 rad per
      // axis across the hinge (the 0.25° rms hinge residual / sqrt 2); with
      // swing angles of rms t ~ 0.3 rad the fit's tilt is ~ s / (t sqrt N) per
      // axis, 0.013° for N = 2093: about 0.02° in all. 0.06° is three times that.
      EXPECT_LE(e.half_deg[k], 0.06) << "hinge-axis, positive half";
      EXPECT_LE(e.full_deg[k], 0.06) << "hinge-axis, full capture";
    } else {
      // The averages' axes on the paper's half (measured: 0.023°, ri-l1 0.065°).
      EXPECT_LE(e.half_deg[k], 0.1) << e.ids[k] << ", positive half";
    }
  }
  // On the full capture (mean angle 0.032 rad) the fit beats every average's axis.
  const std::size_t hinge = e.ids.size() - 1;
  for (std::size_t k = 0; k < hinge; ++k)
    EXPECT_LT(e.full_deg[hinge], e.full_deg[k]) << e.ids[k] << ", full capture";
}

}  // namespace
}  // namespace rotavg
