// hinge-axis, the direct fixed-axis fit: exact on rotations about one axis,
// the same as an independent minimisation of sum w_i |(R_i - I) a|^2 over the
// sphere, invariant as a mean is, and failed where no axis is singled out.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>

#include "rotavg/core/angles.hpp"
#include "rotavg/core/methods.hpp"
#include "rotavg/core/results_csv.hpp"
#include "rotavg/core/results_json.hpp"
#include "test_sets.hpp"

namespace rotavg {
namespace {

Vec3 hinge(const RotationSet& set) {
  const MethodResult r = average("hinge-axis", set);
  EXPECT_EQ(r.status, Status::ok) << r.message;
  EXPECT_TRUE(r.axis_only.has_value());
  return r.axis_only.value_or(Vec3::Zero());
}

// Rotations about `axis` by `angles`, then each turned by a small random tilt.
RotationSet about_axis(const Vec3& axis, const std::vector<double>& angles, double tilt,
                       std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, tilt);
  RotationSet set;
  for (double a : angles)
    set.rotations.push_back(quat_from_rotvec(Vec3(n(rng), n(rng), n(rng))) *
                            quat_from_axis_angle(axis, a));
  return set;
}

// The objective itself, from rotation matrices (not quaternions).
double cost(const RotationSet& set, const Vec3& a) {
  double sum = 0;
  for (std::size_t i = 0; i < set.size(); ++i)
    sum +=
        set.weight(i) * ((matrix_from_quat(set.rotations[i]) - Mat3::Identity()) * a).squaredNorm();
  return sum;
}

// An independent minimiser: a Fibonacci grid on the sphere, then a pattern
// search that halves its step down to 1e-12 rad.
Vec3 minimise_on_sphere(const RotationSet& set) {
  const int n = 200000;
  Vec3 best = Vec3::UnitX();
  double best_cost = cost(set, best);
  for (int k = 0; k < n; ++k) {
    const double z = 1.0 - (2.0 * k + 1.0) / n, r = std::sqrt(1.0 - z * z);
    const double phi = k * kPi * (3.0 - std::sqrt(5.0));
    const Vec3 a(r * std::cos(phi), r * std::sin(phi), z);
    const double c = cost(set, a);
    if (c < best_cost) best_cost = c, best = a;
  }
  for (double step = 0.01; step > 1e-12;) {
    bool moved = false;
    const Vec3 u = best.unitOrthogonal(), v = best.cross(u);
    for (const Vec3& d : {u, Vec3(-u), v, Vec3(-v)}) {
      const Vec3 a = (best + step * d).normalized();
      const double c = cost(set, a);
      if (c < best_cost) best_cost = c, best = a, moved = true;
    }
    if (!moved) step /= 2;
  }
  return best;
}

TEST(HingeAxis, RotationsAboutOneAxisGiveThatAxisExactly) {
  const Vec3 axis = Vec3(0.3, -0.8, 0.5).normalized();
  RotationSet set;
  for (double a : {0.1, -0.3, 0.7, 1.2, -2.0, 3.0})
    set.rotations.push_back(quat_from_axis_angle(axis, a));
  const MethodResult r = average("hinge-axis", set);
  ASSERT_EQ(r.status, Status::ok) << r.message;
  ASSERT_TRUE(r.axis_only);
  EXPECT_LT(line_angle(*r.axis_only, axis), 1e-14);
  EXPECT_GT(r.axis_only->dot(axis), 0) << "the mean twist (2.7 rad total) is positive about +axis";
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_LT(r.residual.max, 1e-14);                           // no sample moves the axis
  EXPECT_EQ(r.rotation.coeffs(), Quat::Identity().coeffs());  // no rotation is claimed
}

TEST(HingeAxis, SignMakesTheMeanTwistPositive) {
  const Vec3 axis = Vec3(0.1, 0.2, -0.9).normalized();
  RotationSet set;
  for (double a : {-0.2, -0.5, 0.1}) set.rotations.push_back(quat_from_axis_angle(axis, a));
  const Vec3 a = hinge(set);
  EXPECT_LT((a + axis).norm(), 1e-14);  // mean twist -0.2 about +axis: the fit is -axis
  double twist = 0;
  for (const Quat& q : set.rotations) twist += twist_angle(q, a);
  EXPECT_GT(twist, 0);
}

TEST(HingeAxis, AgreesWithAMinimisationOverTheSphere) {
  std::mt19937_64 rng(41);
  for (int trial = 0; trial < 4; ++trial) {
    const Quat base = test::random_rotation(rng);
    const Vec3 axis = base * Vec3::UnitZ();
    std::vector<double> angles;
    std::uniform_real_distribution<double> u(-1.2, 1.2), w(0.1, 3.0);
    for (int i = 0; i < 60; ++i) angles.push_back(u(rng));
    RotationSet set = about_axis(axis, angles, 0.02 + 0.05 * trial, rng);
    if (trial % 2)
      for (std::size_t i = 0; i < set.size(); ++i) set.weights.push_back(w(rng));
    const Vec3 fit = hinge(set), grid = minimise_on_sphere(set);
    EXPECT_LT(line_angle(fit, grid), 1e-7) << "trial " << trial;
    EXPECT_LE(cost(set, fit), cost(set, grid) * (1 + 1e-12)) << "trial " << trial;
  }
}

TEST(HingeAxis, InvariantToWeightScaleOrderSignAndDuplicates) {
  std::mt19937_64 rng(43);
  const Vec3 axis = Vec3(-0.4, 0.1, 0.9).normalized();
  std::vector<double> angles;
  std::uniform_real_distribution<double> u(-0.8, 1.0), w(0.5, 2.0);
  for (int i = 0; i < 40; ++i) angles.push_back(u(rng));
  RotationSet set = about_axis(axis, angles, 0.05, rng);
  for (std::size_t i = 0; i < set.size(); ++i) set.weights.push_back(w(rng));
  const Vec3 a = hinge(set);

  RotationSet scaled = set;
  for (double& x : scaled.weights) x *= 1e250;
  EXPECT_LT((hinge(scaled) - a).norm(), 1e-15);
  RotationSet reversed = set;
  std::reverse(reversed.rotations.begin(), reversed.rotations.end());
  std::reverse(reversed.weights.begin(), reversed.weights.end());
  EXPECT_LT((hinge(reversed) - a).norm(), 1e-13);
  RotationSet flipped = set;
  for (std::size_t i = 0; i < flipped.size(); i += 2) flipped.rotations[i].coeffs() *= -1;
  EXPECT_EQ(hinge(flipped), a);  // q q^T and the twist do not see the sign
  RotationSet twice = set;       // every sample twice, or its weight doubled
  twice.rotations.insert(twice.rotations.end(), set.rotations.begin(), set.rotations.end());
  twice.weights.insert(twice.weights.end(), set.weights.begin(), set.weights.end());
  EXPECT_LT((hinge(twice) - a).norm(), 1e-13);
}

TEST(HingeAxis, NoAxisSingledOutIsAFailureNotAnAxis) {
  RotationSet identity;
  identity.rotations = {Quat::Identity()};
  MethodResult r = average("hinge-axis", identity);
  EXPECT_EQ(r.status, Status::failed);
  EXPECT_FALSE(r.axis_only);
  EXPECT_NE(r.message.find("do not rotate"), std::string::npos) << r.message;
  identity.rotations.assign(5, Quat::Identity());
  EXPECT_EQ(average("hinge-axis", identity).status, Status::failed);
  // Equal turns about x and y: every axis in the xy-plane is moved equally little.
  RotationSet plane;
  plane.rotations = {quat_from_axis_angle(Vec3::UnitX(), 0.5),
                     quat_from_axis_angle(Vec3::UnitY(), 0.5)};
  r = average("hinge-axis", plane);
  EXPECT_EQ(r.status, Status::failed);
  EXPECT_NE(r.message.find("not unique"), std::string::npos) << r.message;
  // Test case 1: a cone of axes about z, the same in every direction of the xy-plane.
  EXPECT_EQ(average("hinge-axis", test::case1(50, kPi / 4, kPi / 3)).status, Status::failed);
}

TEST(HingeAxis, OneSampleAndScatteredSamplesCarryCaveats) {
  RotationSet one;
  one.rotations = {quat_from_axis_angle(Vec3(1, 2, 3), 0.4)};
  const MethodResult r = average("hinge-axis", one);
  ASSERT_EQ(r.status, Status::ok);
  EXPECT_LT(line_angle(*r.axis_only, Vec3(1, 2, 3).normalized()), 1e-14);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("one sample"), std::string::npos);
  std::mt19937_64 rng(47);  // a cluster about one rotation: no fixed axis
  const MethodResult c =
      average("hinge-axis", test::clustered(rng, quat_from_rotvec(Vec3(0.4, 0.3, 0.2)), 100, 0.3));
  ASSERT_EQ(c.status, Status::ok) << c.message;
  ASSERT_EQ(c.warnings.size(), 1u) << c.message;
  EXPECT_NE(c.warnings[0].find("do not turn about one fixed axis"), std::string::npos);
}

TEST(HingeAxis, AskedForByNameNotPartOfAll) {
  const std::vector<std::string> all = parse_method_list("all");
  EXPECT_EQ(std::count(all.begin(), all.end(), "hinge-axis"), 0);
  const std::vector<std::string> more = parse_method_list("all,hinge-axis");
  ASSERT_EQ(more.size(), all.size() + 1);
  EXPECT_EQ(more.back(), "hinge-axis");
  EXPECT_TRUE(find_method("hinge-axis")->axis_only);
}

TEST(HingeAxis, JsonHasTheAxisNoAngleAndEachMethodsAngleToIt) {
  std::mt19937_64 rng(53);
  const Vec3 axis = Vec3(0.2, -0.9, 0.1).normalized();
  const RotationSet set = about_axis(axis, {0.2, 0.4, 0.6, 0.3, 0.5}, 0.01, rng);
  const std::vector<MethodResult> results = average_all(parse_method_list("all,hinge-axis"), set);
  const nlohmann::json doc = results_to_json({}, results);
  for (const nlohmann::json& m : doc["methods"]) {
    ASSERT_TRUE(m.contains("angle_to_hinge_axis_deg")) << m["id"];
    ASSERT_TRUE(m["angle_to_hinge_axis_deg"].is_number()) << m["id"];
    EXPECT_GE(m["angle_to_hinge_axis_deg"].get<double>(), 0.0);
    EXPECT_LT(m["angle_to_hinge_axis_deg"].get<double>(), 5.0) << m["id"];
    if (m["id"] != "hinge-axis") continue;
    EXPECT_EQ(m["status"], "ok");
    for (const char* k : {"angle_rad", "angle_deg", "rotvec", "quat_wxyz", "matrix"})
      EXPECT_TRUE(m[k].is_null()) << k;
    const Vec3 a(m["axis"][0].get<double>(), m["axis"][1].get<double>(),
                 m["axis"][2].get<double>());
    EXPECT_NEAR(a.norm(), 1.0, 1e-15);
    EXPECT_EQ(m["angle_to_hinge_axis_deg"].get<double>(), 0.0);
    EXPECT_TRUE(m["residual_deg"]["rms"].is_number());
  }
  // Without hinge-axis the field is absent, as before.
  const nlohmann::json plain = results_to_json({}, average_all(parse_method_list("all"), set));
  EXPECT_FALSE(plain["methods"][0].contains("angle_to_hinge_axis_deg"));
}

TEST(HingeAxis, CsvRowHasTheAxisAndEmptyRotationFields) {
  RotationSet set;
  for (double a : {0.2, 0.5}) set.rotations.push_back(quat_from_axis_angle(Vec3::UnitY(), a));
  const std::string csv = results_csv_text(average_all({"hinge-axis"}, set));
  const std::string header = csv.substr(0, csv.find('\n'));
  const std::string row =
      csv.substr(header.size() + 1, csv.find('\n', header.size() + 1) - header.size() - 1);
  std::vector<std::string> fields;
  std::stringstream split(row);
  for (std::string f; std::getline(split, f, ',');) fields.push_back(f);
  if (row.back() == ',') fields.emplace_back();
  ASSERT_EQ(fields.size(), std::size_t(std::count(header.begin(), header.end(), ',') + 1)) << row;
  EXPECT_EQ(fields[0], "hinge-axis");
  EXPECT_EQ(fields[1], "ok");
  EXPECT_EQ(fields[3], "");  // angle_rad
  EXPECT_EQ(fields[4], "");  // angle_deg
  EXPECT_NEAR(std::stod(fields[5]), 0.0, 1e-15);
  EXPECT_NEAR(std::stod(fields[6]), 1.0, 1e-15);
  EXPECT_NEAR(std::stod(fields[7]), 0.0, 1e-15);
  for (int k = 8; k < 15; ++k) EXPECT_EQ(fields[k], "") << "rotvec and quaternion, field " << k;
  EXPECT_NEAR(std::stod(fields[17]), 0.0, 1e-12);  // no sample moves the axis
}

}  // namespace
}  // namespace rotavg
