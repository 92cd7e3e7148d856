// The survey of a capture (issue 25): model outputs, gaps, and the rigid
// clusters found in a simulated two-segment capture whose segments move apart.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "rotavg/core/markers_survey.hpp"

namespace {

using rotavg::MarkerTrajectories;
using rotavg::Vec3;

// Segment A (4 markers) turning about z, segment B (3 markers) about x and
// sliding, a loose marker L wandering, a Plug-in Gait axis set PELO/A/L/P
// riding on A, a constant point "Mass", and "KneeAngle" flagged by the file.
MarkerTrajectories two_segments(std::size_t frames) {
  MarkerTrajectories m;
  m.labels = {"S:A1", "S:A2", "S:A3", "S:A4", "S:B1", "S:B2", "S:B3",
              "S:L",  "PELO", "PELA", "PELL", "PELP", "Mass", "KneeAngle"};
  m.frames = frames;
  m.rate_hz = 100;
  m.model_output.assign(m.labels.size(), 0);
  m.model_output[13] = 1;
  const Vec3 a[4] = {{60, 0, 0}, {0, 50, 0}, {-40, -30, 10}, {0, 0, 70}};
  const Vec3 b[3] = {{0, 40, 0}, {30, -20, 5}, {-30, 0, 40}};
  std::mt19937 gen(7);
  std::normal_distribution<double> noise(0.0, 0.3);
  for (std::size_t f = 0; f < frames; ++f) {
    const double t = static_cast<double>(f) / 100.0;
    const Eigen::AngleAxisd ra(0.8 * std::sin(2 * t), Vec3::UnitZ());
    const Eigen::AngleAxisd rb(1.1 * std::sin(3 * t + 1), Vec3::UnitX());
    const Vec3 ta(100 * t, 0, 900), tb(100 * t, 300 + 40 * std::sin(t), 500);
    const auto n = [&] { return Vec3(noise(gen), noise(gen), noise(gen)); };
    for (const Vec3& p : a) m.positions.push_back(ra * p + ta + n());
    for (const Vec3& p : b) m.positions.push_back(rb * p + tb + n());
    m.positions.push_back(Vec3(200 * std::sin(5 * t), 100 * t, 700 + 80 * std::cos(4 * t)));
    for (int k = 0; k < 4; ++k) m.positions.push_back(ra * Vec3(10.0 * k, 5, 5) + ta);
    m.positions.push_back(Vec3(70, 0, 0));
    m.positions.push_back(Vec3(10 * t, 20 * t, 0.5));
    for (std::size_t k = 0; k < m.labels.size(); ++k) m.visible.push_back(1);
    m.time.push_back(t);
  }
  for (std::size_t f = 0; f < frames; f += 5) m.visible[f * m.labels.size() + 1] = 0;  // A2: 20%
  return m;
}

TEST(MarkerSurvey, FindsTheTwoSegmentsAndNothingElse) {
  const MarkerTrajectories m = two_segments(400);
  const rotavg::MarkerSurvey s = rotavg::survey_markers(m);
  ASSERT_EQ(s.clusters.size(), 2u);
  EXPECT_EQ(s.clusters[0].list(), "S:A1,S:A2,S:A3,S:A4");
  EXPECT_EQ(s.clusters[1].list(), "S:B1,S:B2,S:B3");
  EXPECT_EQ(s.clusters[0].frames, 320u);  // A2 missing in every 5th frame
  EXPECT_LT(s.clusters[0].spread_mm, 1.0);
  // The RMS radius of A's shape, from its coordinates.
  Vec3 c = Vec3::Zero();
  for (const Vec3& p : {Vec3(60, 0, 0), Vec3(0, 50, 0), Vec3(-40, -30, 10), Vec3(0, 0, 70)}) c += p;
  c /= 4;
  double ss = 0;
  for (const Vec3& p : {Vec3(60, 0, 0), Vec3(0, 50, 0), Vec3(-40, -30, 10), Vec3(0, 0, 70)})
    ss += (p - c).squaredNorm();
  EXPECT_NEAR(s.clusters[0].rms_radius_mm, std::sqrt(ss / 4), 0.5);
  EXPECT_NEAR(s.markers[1].gap_fraction, 0.2, 1e-12);
  EXPECT_EQ(s.markers[0].subject, "S");
  EXPECT_EQ(s.markers[8].subject, "");
}

TEST(MarkerSurvey, ModelOutputsAreApartAndNeverProposed) {
  const MarkerTrajectories m = two_segments(100);
  const std::vector<bool> model = rotavg::model_outputs(m);
  for (std::size_t k = 0; k < m.markers(); ++k)
    EXPECT_EQ(model[k], k >= 8) << m.labels[k];  // PEL*, Mass (constant), KneeAngle (flagged)
  // Without PELP the other three are markers again.
  MarkerTrajectories partial = m;
  partial.labels[11] = "PELX";
  EXPECT_FALSE(rotavg::model_outputs(partial)[8]);
  const rotavg::MarkerSurvey s = rotavg::survey_markers(m);
  EXPECT_EQ(s.model_outputs, 6u);
  for (const rotavg::RigidCluster& c : s.clusters)
    for (std::size_t k : c.markers) EXPECT_LT(k, 8u) << m.labels[k];
}

TEST(MarkerSurvey, DuplicateLabelsAreNeverProposed) {
  MarkerTrajectories m = two_segments(100);
  m.labels[6] = "S:B1";  // two S:B1: --markers could not name them
  const rotavg::MarkerSurvey s = rotavg::survey_markers(m);
  for (const rotavg::RigidCluster& c : s.clusters)
    for (std::size_t k : c.markers) EXPECT_TRUE(k != 4 && k != 6) << c.list();
}

}  // namespace
