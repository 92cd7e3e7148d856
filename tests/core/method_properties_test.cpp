// Properties of the methods: agreement between independent computations,
// bi-invariance, sign invariance, weights, global minimum, honest failure.
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>

#include "rotavg/core/angles.hpp"
#include "rotavg/core/methods.hpp"
#include "test_sets.hpp"

namespace rotavg {
namespace {

using test::angle_between;

// Markley's method: top eigenvector of sum w_i q_i q_i^T, computed here from
// scratch as the independent second computation of the Euclidean mean.
Quat markley(const RotationSet& set) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  for (std::size_t i = 0; i < set.size(); ++i) {
    const Eigen::Vector4d v(set.rotations[i].w(), set.rotations[i].x(), set.rotations[i].y(),
                            set.rotations[i].z());
    m += set.weight(i) * v * v.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(m);
  const Eigen::Vector4d top = eig.eigenvectors().col(3);
  return Quat(top(0), top(1), top(2), top(3));
}

// Straight from Eq. 2-4 with explicit matrices.
Quat svd_of_matrix_mean(const RotationSet& set) {
  Mat3 sum = Mat3::Zero();
  for (std::size_t i = 0; i < set.size(); ++i)
    sum += set.weight(i) * matrix_from_quat(set.rotations[i]);
  Eigen::JacobiSVD<Mat3> svd(sum, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 d = Mat3::Identity();
  d(2, 2) = (svd.matrixU() * svd.matrixV().transpose()).determinant();
  return quat_from_matrix(svd.matrixU() * d * svd.matrixV().transpose());
}

TEST(Euclidean, SvdEqualsPolarAndMarkleyAndExplicitMatrices) {
  std::mt19937_64 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const Quat mean = test::random_rotation(rng);
    RotationSet set = test::clustered(rng, mean, 5 + trial * 3, 0.1 + 0.02 * trial);
    if (trial % 2) {
      std::uniform_real_distribution<double> u(0.1, 2.0);
      for (std::size_t i = 0; i < set.size(); ++i) set.weights.push_back(u(rng));
    }
    const MethodResult svd = average("eu-svd", set);
    const MethodResult pd = average("eu-pd", set);
    ASSERT_EQ(svd.status, Status::ok);
    ASSERT_EQ(pd.status, Status::ok);
    EXPECT_LT(angle_between(svd.rotation, pd.rotation), 1e-12);
    EXPECT_LT(angle_between(svd.rotation, markley(set)), 1e-12);
    EXPECT_LT(angle_between(svd.rotation, svd_of_matrix_mean(set)), 1e-12);
  }
}

TEST(Euclidean, PolarFailsWithReasonWhenDeterminantIsNotPositive) {
  // Rotations by pi about x, y, z: the mean matrix is -I/3, det < 0.
  RotationSet set;
  set.rotations = {Quat(0, 1, 0, 0), Quat(0, 0, 1, 0), Quat(0, 0, 0, 1)};
  const MethodResult pd = average("eu-pd", set);
  EXPECT_EQ(pd.status, Status::failed);
  EXPECT_NE(pd.message.find("det"), std::string::npos) << pd.message;
  // The SVD projection of -I/3 is not unique either; it must say so.
  const MethodResult svd = average("eu-svd", set);
  EXPECT_EQ(svd.status, Status::failed);
  EXPECT_NE(svd.message.find("not unique"), std::string::npos) << svd.message;
}

RotationSet transformed(const RotationSet& set, const Quat& p, const Quat& q) {
  RotationSet out = set;
  for (Quat& r : out.rotations) r = p * r * q;
  return out;
}

TEST(BiInvariance, EuclideanAndRiemannianMeansCommuteWithLeftAndRightProducts) {
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const RotationSet set = test::clustered(rng, test::random_rotation(rng), 30, 0.4);
    const Quat p = test::random_rotation(rng), q = test::random_rotation(rng);
    const RotationSet moved = transformed(set, p, q);
    for (const char* id : {"eu-svd", "eu-pd", "ri-m", "ri-rv", "ri-l1"}) {
      const MethodResult a = average(id, set), b = average(id, moved);
      ASSERT_EQ(a.status, Status::ok) << id << ": " << a.message;
      ASSERT_EQ(b.status, Status::ok) << id << ": " << b.message;
      EXPECT_LT(angle_between(p * a.rotation * q, b.rotation), 1e-10) << id;
    }
  }
}

TEST(BiInvariance, RotationVectorMeanIsNotBiInvariant) {
  std::mt19937_64 rng(13);
  const RotationSet set = test::clustered(rng, test::random_rotation(rng), 30, 0.4);
  const Quat p = test::random_rotation(rng), q = test::random_rotation(rng);
  const MethodResult a = average("rva", set), b = average("rva", transformed(set, p, q));
  EXPECT_GT(angle_between(p * a.rotation * q, b.rotation), 1e-4);
}

TEST(Signs, QuaternionSignsDoNotChangeAnyMethod) {
  std::mt19937_64 rng(17);
  const RotationSet set = test::clustered(rng, test::random_rotation(rng), 40, 0.5);
  RotationSet flipped = set;
  for (std::size_t i = 0; i < flipped.size(); i += 2) flipped.rotations[i].coeffs() *= -1;
  for (const MethodInfo& m : method_catalog()) {
    const MethodResult a = average(m.id, set), b = average(m.id, flipped);
    EXPECT_LT(angle_between(a.rotation, b.rotation), 1e-13) << m.id;
  }
}

TEST(Riemannian, LogAndRotationVectorRealisationsAgree) {
  std::mt19937_64 rng(19);
  for (int trial = 0; trial < 30; ++trial) {
    RotationSet set =
        test::clustered(rng, test::random_rotation(rng), 10 + trial, 0.05 + 0.04 * trial);
    if (trial % 3 == 0) {
      std::uniform_real_distribution<double> u(0.0, 3.0);
      for (std::size_t i = 0; i < set.size(); ++i) set.weights.push_back(u(rng));
    }
    const MethodResult m = average("ri-m", set), rv = average("ri-rv", set);
    ASSERT_EQ(m.status, Status::ok) << m.message;
    ASSERT_EQ(rv.status, Status::ok) << rv.message;
    EXPECT_LT(angle_between(m.rotation, rv.rotation), 1e-9) << "trial " << trial;
    // Newton's method: a handful of iterations from one start where certified.
    if (rv.message.rfind("global minimum (", 0) == 0) {
      EXPECT_LT(m.iterations, 10) << m.message;
      EXPECT_LT(rv.iterations, 10) << rv.message;
    }
  }
}

TEST(Riemannian, ResultIsStationaryForEquation11) {
  std::mt19937_64 rng(23);
  const RotationSet set = test::clustered(rng, test::random_rotation(rng), 200, 0.6);
  const MethodResult rv = average("ri-rv", set);
  ASSERT_EQ(rv.status, Status::ok);
  Vec3 sum = Vec3::Zero();
  for (const Quat& q : set.rotations)
    sum += rotvec_from_quat(rv.rotation.conjugate() * q);  // Eq. 11
  EXPECT_LT(sum.norm() / set.size(), 1e-12);
}

TEST(Weights, IntegerWeightsEqualRepeatedSamples) {
  std::mt19937_64 rng(29);
  const RotationSet base = test::clustered(rng, test::random_rotation(rng), 12, 0.5);
  RotationSet weighted = base, repeated;
  for (std::size_t i = 0; i < base.size(); ++i) {
    const int k = 1 + static_cast<int>(i % 3);
    weighted.weights.push_back(k);
    for (int j = 0; j < k; ++j) repeated.rotations.push_back(base.rotations[i]);
  }
  for (const MethodInfo& m : method_catalog()) {
    const MethodResult a = average(m.id, weighted), b = average(m.id, repeated);
    EXPECT_LT(angle_between(a.rotation, b.rotation), 1e-10) << m.id;
    EXPECT_NEAR(a.residual.rms, b.residual.rms, 1e-10) << m.id;
    EXPECT_NEAR(a.residual.median, b.residual.median, 1e-10) << m.id;
    EXPECT_NEAR(a.residual.max, b.residual.max, 1e-12) << m.id;
  }
}

TEST(Weights, BadWeightsAreClearErrors) {
  RotationSet set = test::case3();
  set.weights = {1, -1, 1};
  EXPECT_THROW(average("qaa", set), std::invalid_argument);
  set.weights = {0, 0, 0};
  EXPECT_THROW(average("qaa", set), std::invalid_argument);
  set.weights = {1, NAN, 1};
  EXPECT_THROW(average("qaa", set), std::invalid_argument);
  set.weights = {1, 1};
  EXPECT_THROW(average("qaa", set), std::invalid_argument);
  EXPECT_THROW(average("qaa", RotationSet{}), std::invalid_argument);
  EXPECT_THROW(average("nope", test::case3()), std::invalid_argument);
}

TEST(GlobalMinimum, RiemannianMeansLeaveAPoorLocalMinimum) {
  // Rz(+-2pi/3): rva is the identity, a stationary point with cost 2 (2pi/3)^2;
  // the global minimum is Rz(pi) with cost 2 (pi/3)^2.
  RotationSet set;
  set.rotations = {quat_from_rotvec(Vec3(0, 0, 2 * kPi / 3)),
                   quat_from_rotvec(Vec3(0, 0, -2 * kPi / 3))};
  for (const char* id : {"ri-rv", "ri-m"}) {
    const MethodResult r = average(id, set);
    ASSERT_EQ(r.status, Status::ok) << id << ": " << r.message;
    EXPECT_NEAR(rotation_angle(r.rotation), kPi, 1e-9) << id;
    // Both samples are 60 deg from Rz(pi): once found, it is certified.
    EXPECT_EQ(r.message.rfind("global minimum (all samples", 0), 0u) << r.message;
  }
}

TEST(GlobalMinimum, ClusteredDataIsCertified) {
  std::mt19937_64 rng(31);
  const RotationSet set = test::clustered(rng, test::random_rotation(rng), 50, 0.2);
  const MethodResult r = average("ri-rv", set);
  ASSERT_EQ(r.status, Status::ok);
  EXPECT_NE(r.message.find("global minimum (all samples within 90 deg"), std::string::npos);
}

TEST(Failure, LogMeanFailsWhereThePrincipalLogDoesNotExist) {
  // rva of {Rz(pi), Rz(-pi/2), Rz(-pi/2)} is the identity, exactly pi from Rz(pi).
  RotationSet set;
  set.rotations = {quat_from_rotvec(Vec3(0, 0, kPi)), quat_from_rotvec(Vec3(0, 0, -kPi / 2)),
                   quat_from_rotvec(Vec3(0, 0, -kPi / 2))};
  const MethodResult m = average("ri-m", set);
  EXPECT_EQ(m.status, Status::failed);
  EXPECT_NE(m.message.find("principal logarithm"), std::string::npos) << m.message;
  // ri-rv handles the cut locus and finds the global minimum Rz(-2pi/3).
  const MethodResult rv = average("ri-rv", set);
  ASSERT_EQ(rv.status, Status::ok) << rv.message;
  EXPECT_LT(angle_between(rv.rotation, quat_from_rotvec(Vec3(0, 0, -2 * kPi / 3))), 1e-9);
}

TEST(Failure, IterationLimitIsReportedNotDressedAsOk) {
  SolverOptions one;
  one.max_iterations = 1;
  std::mt19937_64 rng(37);
  const RotationSet set = test::clustered(rng, test::random_rotation(rng), 100, 0.8);
  for (const char* id : {"ri-m", "ri-rv", "ri-l1"}) {
    const MethodResult r = average(id, set, one);
    EXPECT_EQ(r.status, Status::not_converged) << id;
    EXPECT_FALSE(r.message.empty()) << id;
  }
}

TEST(Median, OddSamplesAboutOneAxisGiveTheMiddleAngle) {
  RotationSet set;
  for (double a : {0.1, 0.25, 0.3, 0.9, 1.4})
    set.rotations.push_back(quat_from_rotvec(Vec3(a, 0, 0)));
  const MethodResult r = average("ri-l1", set);
  ASSERT_EQ(r.status, Status::ok) << r.message;
  EXPECT_LT(angle_between(r.rotation, quat_from_rotvec(Vec3(0.3, 0, 0))), 1e-9);
}

TEST(Median, ResistsAnOutlierBetterThanTheMean) {
  std::mt19937_64 rng(41);
  const Quat truth = test::random_rotation(rng);
  RotationSet set = test::clustered(rng, truth, 40, 0.02);
  for (int k = 0; k < 8; ++k) set.rotations.push_back(truth * quat_from_rotvec(Vec3(2.0, 0, 0)));
  const double l1 = angle_between(average("ri-l1", set).rotation, truth);
  const double l2 = angle_between(average("ri-rv", set).rotation, truth);
  EXPECT_LT(l1, 0.02);
  EXPECT_GT(l2, 0.2);
}

TEST(Residuals, StatisticsOfKnownAngles) {
  RotationSet set;
  for (double a : {0.1, 0.2, 0.4, 0.8}) set.rotations.push_back(quat_from_rotvec(Vec3(0, a, 0)));
  const Residuals r = summarize_residuals(set, residual_angles(set, Quat::Identity()));
  EXPECT_NEAR(r.rms, std::sqrt((0.01 + 0.04 + 0.16 + 0.64) / 4), 1e-15);
  EXPECT_NEAR(r.median, 0.3, 1e-15);
  EXPECT_NEAR(r.max, 0.8, 1e-15);
}

}  // namespace
}  // namespace rotavg

namespace rotavg {
namespace {

TEST(Cancel, IterativeMethodsStopAndSaySo) {
  std::atomic<bool> stop{true};
  SolverOptions options;
  options.cancel = &stop;
  std::mt19937_64 rng(43);
  const RotationSet set = test::clustered(rng, test::random_rotation(rng), 100, 0.3);
  for (const char* id : {"ri-m", "ri-rv", "ri-l1", "ri-trim"}) {
    const MethodResult r = average(id, set, options);
    EXPECT_EQ(r.status, Status::failed) << id;
    EXPECT_EQ(r.message, "cancelled") << id;
  }
  stop = false;
  EXPECT_EQ(average("ri-rv", set, options).status, Status::ok);
}

}  // namespace
}  // namespace rotavg
