// The per-frame rigid fit and the reference shapes (markers.hpp).
#include <gtest/gtest.h>

#include "marker_test_util.hpp"

namespace {

using namespace markertest;
using rotavg::fit_frame;
using rotavg::fit_markers;
using rotavg::MarkerFitOptions;
using rotavg::ReferenceShape;

TEST(FitFrame, RecoversAKnownRotationExactly) {
  const Vec3 ref[4] = {{1, 0, 0}, {0, 2, 0}, {0, 0, 3}, {1, 1, 1}};
  const Quat r = Quat(0.3, -0.5, 0.7, 0.2).normalized();
  Vec3 y[4];
  for (int k = 0; k < 4; ++k) y[k] = r * ref[k] + Vec3(5, -6, 7);
  const std::uint8_t seen[4] = {1, 1, 1, 1};
  Quat q;
  double rms = -1;
  ASSERT_TRUE(fit_frame(ref, y, seen, 4, q, rms));
  EXPECT_LT(angle_between(q, r), 1e-12);
  EXPECT_LT(rms, 1e-7);
}

TEST(FitFrame, HalfTurnsAndMirrorsStayProper) {
  const Vec3 ref[3] = {{1, 0, 0}, {0, 1, 0}, {-1, -1, 0}};
  const Quat r(Eigen::AngleAxisd(M_PI, Vec3(1, 1, 0).normalized()));
  Vec3 y[3];
  for (int k = 0; k < 3; ++k) y[k] = r * ref[k];
  const std::uint8_t seen[3] = {1, 1, 1};
  Quat q;
  double rms = 0;
  ASSERT_TRUE(fit_frame(ref, y, seen, 3, q, rms));  // three coplanar points: a rank-2 problem
  EXPECT_LT(angle_between(q, r), 1e-9);
  // A mirror image cannot be met by a rotation: the best proper one, det = +1.
  for (int k = 0; k < 3; ++k) y[k] = Vec3(ref[k].x(), ref[k].y(), -ref[k].z()) + Vec3(0, 0, 1);
  const Vec3 ref3[4] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 0}};
  Vec3 y3[4];
  for (int k = 0; k < 4; ++k) y3[k] = Vec3(ref3[k].x(), ref3[k].y(), -ref3[k].z());
  const std::uint8_t seen4[4] = {1, 1, 1, 1};
  ASSERT_TRUE(fit_frame(ref3, y3, seen4, 4, q, rms));
  EXPECT_NEAR(q.norm(), 1.0, 1e-12);
  EXPECT_NEAR(q.toRotationMatrix().determinant(), 1.0, 1e-12);
  EXPECT_GT(rms, 0.1);
}

TEST(FitFrame, RefusesFewerThanThreeAndCollinearMarkers) {
  const Vec3 ref[4] = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}};
  const Vec3* y = ref;
  Quat q;
  double rms;
  const std::uint8_t two[4] = {1, 1, 0, 0}, line[4] = {1, 1, 1, 0}, plane[4] = {1, 1, 0, 1};
  EXPECT_FALSE(fit_frame(ref, y, two, 4, q, rms));
  EXPECT_FALSE(fit_frame(ref, y, line, 4, q, rms));
  EXPECT_TRUE(fit_frame(ref, y, plane, 4, q, rms));
}

TEST(FitMarkers, GapsAndBothReferencesGiveTheTurn) {
  const Vec3 axis(0.2, -1, 0.3);
  const MarkerTrajectories m = turning_cluster(200, axis, 1);
  for (ReferenceShape ref : {ReferenceShape::mean, ReferenceShape::first}) {
    MarkerFitOptions o;
    o.reference = ref;
    const rotavg::MarkerFit fit = fit_markers(m, o);
    ASSERT_EQ(fit.set.size(), 200u);
    EXPECT_EQ(fit.dropped, 0u);
    if (ref == ReferenceShape::first) {
      EXPECT_LT(angle_between(fit.set.rotations[0], Quat::Identity()), 1e-12);
    }
    for (std::size_t f = 0; f < 200; ++f) {
      const Quat want(Eigen::AngleAxisd(0.01 * static_cast<double>(f), axis.normalized()));
      EXPECT_LT(angle_between(fit.set.rotations[0].conjugate() * fit.set.rotations[f], want), 1e-9)
          << f;
      EXPECT_LT(fit.rms_mm[f], 1e-6);
    }
    EXPECT_EQ(fit.set.labels[100], "1");
    if (ref == ReferenceShape::mean) {  // the mean pose: the middle of the turn
      const Quat middle(Eigen::AngleAxisd(0.01 * 99.5, axis.normalized()));
      EXPECT_LT(angle_between(fit.set.rotations[0], middle.conjugate()), 1e-3);
    }
    EXPECT_DOUBLE_EQ(fit.time[150], 1.5);
  }
}

TEST(FitMarkers, DropsAndCountsFramesOfTooFewMarkers) {
  MarkerTrajectories m = turning_cluster(20, Vec3(0, 0, 1));
  for (std::size_t f : {4u, 9u}) {
    m.visible[f * 4 + 0] = 0;
    m.visible[f * 4 + 1] = 0;
  }
  const rotavg::MarkerFit fit = fit_markers(m);
  EXPECT_EQ(fit.dropped, 2u);
  EXPECT_EQ(fit.set.size(), 18u);
  EXPECT_EQ(fit.frame[4], 5u);
}

TEST(FitMarkers, MeanShapeAveragesTheNoise) {
  MarkerTrajectories m = turning_cluster(400, Vec3(1, 0, 0));
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.0, 0.5);
  for (Vec3& p : m.positions) p += Vec3(g(rng), g(rng), g(rng));
  MarkerFitOptions first, mean;
  first.reference = ReferenceShape::first;
  const rotavg::MarkerFit a = fit_markers(m, first), b = fit_markers(m, mean);
  EXPECT_GT(b.iterations, 1);
  double ea = 0, eb = 0;  // error of the shapes' sizes against the true 50 mm arm
  ea = std::abs((a.reference[0] - a.reference[1]).norm() - std::hypot(50.0, 40.0));
  eb = std::abs((b.reference[0] - b.reference[1]).norm() - std::hypot(50.0, 40.0));
  EXPECT_LT(eb, 0.2);
  EXPECT_LT(eb, ea + 0.05);
  double rms_a = 0, rms_b = 0;
  for (std::size_t i = 0; i < 400; ++i) {
    rms_a += a.rms_mm[i];
    rms_b += b.rms_mm[i];
  }
  EXPECT_LT(rms_b, rms_a);  // the mean shape fits the frames better than one noisy frame
}

TEST(SelectMarkers, NamesOrderAndErrors) {
  MarkerTrajectories m = turning_cluster(3, Vec3(0, 0, 1));
  m.labels = {"Sub:LASI", "Sub:RASI", "Sub:LPSI", "Other:LASI"};
  EXPECT_EQ(rotavg::select_markers(m, "Sub:RASI, sub:lpsi,Sub:LASI"),
            (std::vector<std::size_t>{1, 2, 0}));
  EXPECT_EQ(rotavg::select_markers(m, "RASI,LPSI,Other:LASI"), (std::vector<std::size_t>{1, 2, 3}));
  const auto message = [&](const std::string& list) {
    try {
      rotavg::select_markers(m, list);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("LASI,RASI,LPSI").find("ambiguous (Sub:LASI, Other:LASI; points "),
            std::string::npos);
  EXPECT_NE(message("RASI,NOPE,LPSI").find("no marker 'NOPE'"), std::string::npos);
  EXPECT_NE(message("RASI,RASI,LPSI").find("named twice"), std::string::npos);
  EXPECT_NE(message("RASI,LPSI").find("at least 3 markers"), std::string::npos);
  m.labels = {"A", "B", "a", "C"};
  EXPECT_NE(message("").find("two markers are called"), std::string::npos);
}

TEST(MarkerUnits, KnownUnits) {
  EXPECT_EQ(rotavg::millimetres_per_unit("MM"), 1.0);
  EXPECT_EQ(rotavg::millimetres_per_unit(" m "), 1000.0);
  EXPECT_EQ(rotavg::millimetres_per_unit("cm"), 10.0);
  EXPECT_EQ(rotavg::millimetres_per_unit("in"), 25.4);
  EXPECT_EQ(rotavg::millimetres_per_unit("furlong"), 0.0);
}

}  // namespace
