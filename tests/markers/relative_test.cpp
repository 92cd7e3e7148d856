// --relative-to (issue 25): a simulated two-segment hinge, both segments
// moving, with noise and gaps; the joint's rotations R_p^T R_c give back the
// hinge axis in the parent's frame within 0.2 degrees through hinge-axis.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <iostream>
#include <random>

#include "marker_test_util.hpp"
#include "rotavg/core/angles.hpp"
#include "rotavg/core/io/write_markers.hpp"
#include "rotavg/core/methods.hpp"

namespace {

using namespace markertest;

const Vec3 kAxis = Vec3(0.2, 1.0, -0.15).normalized();  // in the thigh's frame

// A thigh T1..T4 swinging and turning about two axes while moving forward, and
// a shank S1..S4 hinged to it at its distal end about kAxis; 0.3 mm noise,
// every marker missing in about 3% of the frames (frame 0 complete). At t = 0
// the thigh's frame is the capture's.
MarkerTrajectories knee(std::size_t frames) {
  MarkerTrajectories m;
  m.labels = {"T1", "T2", "T3", "T4", "S1", "S2", "S3", "S4"};
  m.frames = frames;
  m.rate_hz = 100;
  const Vec3 thigh[4] = {{60, 0, -100}, {0, 55, -150}, {-45, -30, -200}, {10, 0, -260}};
  const Vec3 shank[4] = {{55, 10, -120}, {0, 60, -180}, {-50, -20, -230}, {5, -5, -300}};
  const Vec3 knee_point(0, 0, -420);
  std::mt19937 gen(11);
  std::normal_distribution<double> noise(0.0, 0.3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (std::size_t f = 0; f < frames; ++f) {
    const double t = static_cast<double>(f) / m.rate_hz;
    const Eigen::Matrix3d p =
        (Eigen::AngleAxisd(0.5 * std::sin(1.3 * t), Vec3(1, 0.2, 0).normalized()) *
         Eigen::AngleAxisd(0.3 * std::sin(2.1 * t), Vec3(0, 0.3, 1).normalized()))
            .toRotationMatrix();
    const Vec3 origin(300 * t, 50 * std::sin(t), 900);
    const Eigen::Matrix3d hinge =
        Eigen::AngleAxisd(0.6 * (1 - std::cos(2.5 * t)), kAxis).toRotationMatrix();
    const auto n = [&] { return Vec3(noise(gen), noise(gen), noise(gen)); };
    for (const Vec3& q : thigh) m.positions.push_back(origin + p * q + n());
    for (const Vec3& q : shank) m.positions.push_back(origin + p * (knee_point + hinge * q) + n());
    for (int k = 0; k < 8; ++k) m.visible.push_back(f == 0 || u(gen) > 0.03 ? 1 : 0);
    m.time.push_back(t);
  }
  for (std::size_t i = 0; i < m.positions.size(); ++i)
    if (!m.visible[i]) m.positions[i] = Vec3::Zero();
  return m;
}

Vec3 hinge_axis(const rotavg::RotationSet& set) {
  const std::vector<rotavg::MethodResult> r = rotavg::average_all({"hinge-axis"}, set);
  EXPECT_NE(r.at(0).status, rotavg::Status::failed) << r.at(0).message;
  return rotavg::result_axis(r.at(0)).value();
}

double degrees_between(const Vec3& a, const Vec3& b) {
  return rotavg::to_degrees(std::acos(std::min(1.0, std::abs(a.normalized().dot(b.normalized())))));
}

// The thigh's frame as the fit defines it: its reference shape. The turn Q
// from the simulated body frame to it (a Kabsch fit of the noiseless shape to
// the reference) takes kAxis there.
Vec3 axis_in_reference(const MarkerTrajectories& m, rotavg::ReferenceShape reference) {
  rotavg::MarkerFitOptions thigh;
  thigh.markers = "T1,T2,T3,T4";
  thigh.reference = reference;
  const rotavg::MarkerFit t = rotavg::fit_markers(m, thigh);
  const Vec3 body[4] = {{60, 0, -100}, {0, 55, -150}, {-45, -30, -200}, {10, 0, -260}};
  const std::uint8_t seen[4] = {1, 1, 1, 1};
  Quat q;
  double rms = 0;
  EXPECT_TRUE(rotavg::fit_frame(body, t.reference.data(), seen, 4, q, rms));
  return q * kAxis;
}

TEST(RelativeTo, TheKneeHingeAxisInTheThighsFrame) {
  const MarkerTrajectories m = knee(1500);
  const auto path = temp_file("knee.trc", rotavg::io::trc_text(m, "knee.trc"));
  rotavg::io::ReadOptions o;
  o.markers = "S1,S2,S3,S4";
  o.relative_to = "T1,T2,T3,T4";
  for (const char* reference : {"first", "mean"}) {
    SCOPED_TRACE(reference);
    o.reference = reference;
    const rotavg::io::ReadResult r = rotavg::io::read_rotations(path.string(), o);
    ASSERT_TRUE(r.markers);
    EXPECT_EQ(r.markers->parent, (std::vector<std::string>{"T1", "T2", "T3", "T4"}));
    EXPECT_GT(r.markers->dropped, 0u);  // two of a cluster's four missing
    EXPECT_LT(r.markers->dropped, 100u);
    const Vec3 truth = axis_in_reference(
        m, o.reference == "first" ? rotavg::ReferenceShape::first : rotavg::ReferenceShape::mean);
    const double off = degrees_between(hinge_axis(r.set), truth);
    EXPECT_LT(off, 0.2);
    std::cout << reference << ": the hinge axis within " << off << " deg\n";
  }
  // The shank alone (in the capture's frame) is no hinge: the thigh moves.
  rotavg::io::ReadOptions alone = o;
  alone.relative_to.clear();
  EXPECT_GT(degrees_between(hinge_axis(rotavg::io::read_rotations(path.string(), alone).set),
                            axis_in_reference(m, rotavg::ReferenceShape::mean)),
            2.0);
}

TEST(RelativeTo, ParentErrorsAreNamed) {
  const MarkerTrajectories m = knee(400);
  const std::string bytes = rotavg::io::trc_text(m, "knee.trc");
  rotavg::io::ReadOptions o;
  o.markers = "S1,S2,S3";
  o.relative_to = "T1,X9,T3";
  EXPECT_NE(read_error("knee.trc", bytes, o).find("--relative-to: --markers: no marker 'X9'"),
            std::string::npos)
      << read_error("knee.trc", bytes, o);
  o.relative_to = "T1,T2,S1,S2";  // across the knee: not one rigid body
  EXPECT_NE(
      read_error("knee.trc", bytes, o).find("--relative-to: 4 markers are not one rigid body"),
      std::string::npos)
      << read_error("knee.trc", bytes, o);
}

}  // namespace
