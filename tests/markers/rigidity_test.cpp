// The rigidity check of a fitted cluster (issue 25): a segment passes, two
// segments fitted as one fail and the markers moving most are named.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "marker_test_util.hpp"
#include "rotavg/core/io/write_markers.hpp"
#include "rotavg/core/markers_rigidity.hpp"

namespace {

using namespace markertest;

// Markers A1..A3 turning about z, B1..B3 about x, 1 mm noise.
MarkerTrajectories two_bodies() {
  MarkerTrajectories m;
  m.labels = {"A1", "A2", "A3", "B1", "B2", "B3"};
  m.frames = 300;
  m.rate_hz = 100;
  std::mt19937 gen(3);
  std::normal_distribution<double> noise(0.0, 1.0);
  const Vec3 a[3] = {{80, 0, 0}, {0, 60, 0}, {-50, -40, 20}};
  const Vec3 b[3] = {{0, 70, 0}, {40, -30, 0}, {-40, 0, 50}};
  for (std::size_t f = 0; f < m.frames; ++f) {
    const double t = static_cast<double>(f) / 100.0;
    const Eigen::AngleAxisd ra(std::sin(2 * t), Vec3::UnitZ()),
        rb(1.2 * std::sin(3 * t), Vec3::UnitX());
    for (const Vec3& p : a)
      m.positions.push_back(ra * p + Vec3(0, 0, 800) + Vec3(noise(gen), noise(gen), noise(gen)));
    for (const Vec3& p : b)
      m.positions.push_back(rb * p + Vec3(0, 0, 500) + Vec3(noise(gen), noise(gen), noise(gen)));
    for (int k = 0; k < 6; ++k) m.visible.push_back(1);
    m.time.push_back(t);
  }
  return m;
}

TEST(Rigidity, ASegmentPassesTwoFail) {
  const MarkerTrajectories m = two_bodies();
  rotavg::MarkerFitOptions one;
  one.markers = "A1,A2,A3";
  const rotavg::Rigidity a = rotavg::check_rigidity(m, rotavg::fit_markers(m, one));
  EXPECT_TRUE(a.rigid()) << a.describe();
  // 1 mm noise on each coordinate of a 60 mm cluster: about 2% at most.
  EXPECT_LT(a.ratio, 0.03);
  EXPECT_TRUE(a.worst.empty());
  const rotavg::Rigidity both = rotavg::check_rigidity(m, rotavg::fit_markers(m, {}));
  EXPECT_FALSE(both.rigid()) << both.describe();
  EXPECT_GT(both.ratio, rotavg::kRigidityBound);
  ASSERT_FALSE(both.worst.empty());
  EXPECT_GT(both.worst[0].second, 10.0);
  EXPECT_NE(both.describe().find("the markers moving most against the others: "),
            std::string::npos);
}

TEST(Rigidity, ReadingRefusesUnlessAllowed) {
  const MarkerTrajectories m = two_bodies();
  const std::string bytes = rotavg::io::trc_text(m, "two.trc");
  const std::string e = read_error("two.trc", bytes);
  EXPECT_NE(e.find("6 markers are not one rigid body"), std::string::npos) << e;
  EXPECT_NE(e.find("--list"), std::string::npos) << e;
  EXPECT_NE(e.find("--allow-nonrigid"), std::string::npos) << e;
  rotavg::io::ReadOptions allow;
  allow.allow_nonrigid = true;
  const rotavg::io::ReadResult r =
      rotavg::io::read_rotations(temp_file("two.trc", bytes).string(), allow);
  ASSERT_TRUE(r.markers);
  EXPECT_NE(r.markers->nonrigid.find("not a rigid cluster (--allow-nonrigid)"), std::string::npos);
  EXPECT_GT(r.markers->rigidity, rotavg::kRigidityBound);
}

}  // namespace
