// The whole pipeline on the simulated capture of test case 4 (Sharf, Wolf &
// Rubin 2010, Section 4.5): markers (C3D and TRC) -> rotations -> every
// method -> its axis is the simulated hinge axis within 0.1 degrees.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>

#include "marker_test_util.hpp"
#include "rotavg/core/angles.hpp"
#include "rotavg/core/generators.hpp"
#include "rotavg/core/io/write_markers.hpp"
#include "rotavg/core/methods.hpp"

namespace {

using namespace markertest;

// The paper's half: rotations with a positive angle about the swing's
// principal direction (the cloud's first principal axis of rotation vectors).
rotavg::RotationSet positive_half(const rotavg::RotationSet& all, const Vec3& direction) {
  rotavg::RotationSet half;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (rotavg::rotvec_from_quat(all.rotations[i]).dot(direction) > 0.0) {
      half.rotations.push_back(all.rotations[i]);
      if (all.weighted()) half.weights.push_back(all.weights[i]);
    }
  }
  return half;
}

Vec3 principal_direction(const rotavg::RotationSet& set) {
  Eigen::Matrix3d s = Eigen::Matrix3d::Zero();
  for (const Quat& q : set.rotations) {
    const Vec3 v = rotavg::rotvec_from_quat(q);
    s += v * v.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> e(s);
  return e.eigenvectors().col(2);
}

void check_axis(const std::string& file, const std::string& weights) {
  rotavg::io::ReadOptions o;
  o.weights_column = weights;
  const rotavg::io::ReadResult r = rotavg::io::read_rotations(file, o);
  ASSERT_TRUE(r.markers);
  EXPECT_EQ(r.set.size() + r.markers->dropped, 4000u);
  const Vec3 truth = rotavg::PendulumOptions{}.hinge_axis.normalized();
  const Vec3 dir = principal_direction(r.set);
  const rotavg::RotationSet half = positive_half(r.set, dir.dot(truth) > 0 ? dir : -dir);
  EXPECT_GT(half.size(), 1500u);
  EXPECT_LT(half.size(), 2500u);
  std::vector<std::string> ids;
  for (const rotavg::MethodInfo& info : rotavg::method_catalog()) ids.push_back(info.id);
  for (const rotavg::MethodResult& m : rotavg::average_all(ids, half)) {
    ASSERT_NE(m.status, rotavg::Status::failed) << m.id;
    const rotavg::Vec3 axis = rotavg::result_axis(m).value();  // hinge-axis's too
    const double off = std::acos(std::min(1.0, std::abs(axis.dot(truth)))) * 180.0 / rotavg::kPi;
    EXPECT_LT(off, 0.1) << file << " " << m.id << " axis " << axis.transpose();
    EXPECT_GT(axis.dot(truth), 0.0) << m.id;
  }
}

TEST(MarkerPipeline, SimulatedCaptureRecoversTheHingeAxis) {
  const MarkerTrajectories m = rotavg::generate_pendulum_markers();
  std::size_t gaps = 0;
  for (std::uint8_t v : m.visible) gaps += v == 0;
  EXPECT_GT(gaps, 60u);  // a few percent of 4000 frames lack a marker
  EXPECT_LT(gaps, 200u);
  const auto c3d = temp_file("pendulum.c3d", rotavg::io::c3d_bytes(m));
  const auto trc = temp_file("pendulum.trc", rotavg::io::trc_text(m, "pendulum.trc"));
  check_axis(c3d.string(), "");
  check_axis(trc.string(), "fit");
}

}  // namespace
