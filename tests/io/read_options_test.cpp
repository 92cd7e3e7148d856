// Normalisation warnings, --orthonormalize, weights, labels, --degrees.
#include "io_test_util.hpp"

namespace {

using iotest::angle_between;
using iotest::error_of;
using iotest::join;
using iotest::parse;
using iotest::Quat;

TEST(ReadOptions, NearlyUnitQuaternionsAreNormalisedWithAWarning) {
  const double s = 1.0 + 4e-7;  // within 1e-6 of unit length
  const auto r = parse("qw,qx,qy,qz\n" + join({0.6 * s, 0.0, 0.8 * s, 0.0}) + "\n");
  ASSERT_EQ(r.set.size(), 1u);
  EXPECT_NEAR(r.set.rotations[0].norm(), 1.0, 1e-15);
  EXPECT_NEAR(r.set.rotations[0].w(), 0.6, 1e-15);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_EQ(r.warnings[0].rfind("t.csv:2:1: quaternion norm 1.0000004", 0), 0u) << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("normalised"), std::string::npos);
}

TEST(ReadOptions, PrintedDigitsNeedNoWarning) {
  // 17 significant digits of a unit quaternion: exact to rounding, no warning.
  std::string text = "qw,qx,qy,qz\n";
  for (const Quat& q : iotest::random_rotations(100, 11)) {
    text += join({q.w(), q.x(), q.y(), q.z()}) + "\n";
  }
  EXPECT_TRUE(parse(text).warnings.empty());
}

TEST(ReadOptions, ManyWarningsCollapseIntoACount) {
  std::string text = "qw,qx,qy,qz\n";
  for (int i = 0; i < 100; ++i) text += "1.0000005,0,0,0\n";
  const auto r = parse(text);
  EXPECT_EQ(r.set.size(), 100u);
  ASSERT_EQ(r.warnings.size(), 6u);
  EXPECT_EQ(r.warnings[4].rfind("t.csv:6:1:", 0), 0u) << r.warnings[4];
  EXPECT_EQ(r.warnings[5], "t.csv: ... and 95 more warnings like these");
}

TEST(ReadOptions, OrthonormalizeProjectsOntoTheNearestRotation) {
  // M = R (I + S) with S symmetric and small: its polar factor, the nearest
  // rotation, is exactly R.
  std::string text;
  std::vector<Quat> want = iotest::random_rotations(5, 12);
  Eigen::Matrix3d s;
  s << 2, 1, 0, 1, -1, 3, 0, 3, 1;
  s *= 1e-3;
  for (const Quat& q : want) {
    const Eigen::Matrix3d m = q.toRotationMatrix() * (Eigen::Matrix3d::Identity() + s);
    std::vector<double> row;
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) row.push_back(m(i, j));
    }
    text += join(row) + "\n";
  }
  const auto e = error_of(text);
  EXPECT_EQ(e.line, 1);
  EXPECT_NE(e.message.find("--orthonormalize"), std::string::npos) << e.what();

  rotavg::io::ReadOptions o;
  o.orthonormalize = true;
  const auto r = parse(text, o);
  ASSERT_EQ(r.set.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_LT(angle_between(want[i], r.set.rotations[i]), 1e-12);
  }
  ASSERT_EQ(r.warnings.size(), 5u);
  EXPECT_NE(r.warnings[0].find("projected onto the nearest rotation"), std::string::npos);
}

TEST(ReadOptions, MatricesOrthonormalTo1e6AreAccepted) {
  const auto r = parse("1,0,0,0,1,0,0,0,1.0000002\n");
  ASSERT_EQ(r.set.size(), 1u);
  EXPECT_LT(angle_between(Quat::Identity(), r.set.rotations[0]), 1e-12);
  EXPECT_TRUE(r.warnings.empty());
}

TEST(ReadOptions, WeightsByNameOrNumber) {
  const std::string text = "qw,qx,qy,qz,weight\n1,0,0,0,2.5\n0,1,0,0,0\n";
  rotavg::io::ReadOptions o;
  o.weights_column = "Weight";
  const auto by_name = parse(text, o);
  ASSERT_TRUE(by_name.set.weighted());
  EXPECT_EQ(by_name.set.weights, (std::vector<double>{2.5, 0.0}));
  o.weights_column = "5";
  EXPECT_EQ(parse(text, o).set.weights, by_name.set.weights);
  // Without a header the weight column is left out of the format detection.
  o.weights_column = "1";
  const auto headerless = parse("3,0.1,0.2,0.3\n4,0,0,0\n", o);
  EXPECT_EQ(headerless.format, "rotvec");
  EXPECT_EQ(headerless.set.weights, (std::vector<double>{3.0, 4.0}));
}

// A column named `weight` is used unless the options say "none": a file with
// weights is not averaged as if it had none (the GUI and the CLI alike).
TEST(ReadOptions, AColumnNamedWeightIsTheWeightsUnlessNone) {
  const std::string text = "qw,qx,qy,qz,Weights\n1,0,0,0,2.5\n0,1,0,0,1\n";
  const auto found = parse(text);
  ASSERT_TRUE(found.set.weighted());
  EXPECT_EQ(found.set.weights, (std::vector<double>{2.5, 1.0}));
  EXPECT_EQ(found.weights_column, "Weights");
  EXPECT_EQ(found.header, (std::vector<std::string>{"qw", "qx", "qy", "qz", "Weights"}));
  EXPECT_EQ(found.format, "quat-wxyz");
  rotavg::io::ReadOptions o;
  o.weights_column = "none";
  const auto ignored = parse(text, o);
  EXPECT_FALSE(ignored.set.weighted());
  EXPECT_TRUE(ignored.weights_column.empty());
  EXPECT_EQ(ignored.set.size(), 2u);
  // Without a header nothing is guessed; a number names the column.
  o.weights_column = "5";
  o.format = "quat-wxyz";
  const auto numbered = parse("1,0,0,0,2\n0,1,0,0,1\n", o);
  EXPECT_EQ(numbered.weights_column, "column 5");
  // A column the options name as the labels is not also taken as the weights.
  rotavg::io::ReadOptions labelled;
  labelled.label_column = "weights";
  const auto labels = parse(text, labelled);
  EXPECT_FALSE(labels.set.weighted());
  EXPECT_EQ(labels.set.labels, (std::vector<std::string>{"2.5", "1"}));
  EXPECT_FALSE(parse("1,0,0,0\n0,1,0,0\n", "quat-wxyz").set.weighted());
}

TEST(ReadOptions, LabelsAndTimes) {
  const auto r = parse(
      "label,qw,qx,qy,qz\nfirst,1,0,0,0\n\"a, \"\"quoted\"\" one\",1,0,0,0\n"
      "  ,1,0,0,0\nπ/2,1,0,0,0\n");
  EXPECT_EQ(r.set.labels, (std::vector<std::string>{"first", "a, \"quoted\" one", "", "π/2"}));
  // A time column is also read as numbers (read_times_test): a text label there needs none.
  rotavg::io::ReadOptions untimed;
  untimed.time_column = "none";
  const auto t = parse("time\tqw\tqx\tqy\tqz\n0.002\t1\t0\t0\t0\nframe 2 \t1\t0\t0\t0\n", untimed);
  EXPECT_EQ(t.set.labels, (std::vector<std::string>{"0.002", "frame 2"}));
  const auto ws = parse("label qw qx qy qz\n\"frame 1\"  1 0 0 0\n");
  EXPECT_EQ(ws.set.labels, (std::vector<std::string>{"frame 1"}));
  rotavg::io::ReadOptions o;
  o.label_column = "1";
  o.format = "rotvec";
  const auto numbered = parse("a 0 0 0\nb 0 0 1\n", o);
  EXPECT_EQ(numbered.set.labels, (std::vector<std::string>{"a", "b"}));
}

TEST(ReadOptions, DegreesAndOrthonormalizeWarnWhenMeaningless) {
  rotavg::io::ReadOptions o;
  o.degrees = true;
  o.orthonormalize = true;
  const auto r = parse("qw,qx,qy,qz\n1,0,0,0\n", o);
  ASSERT_EQ(r.warnings.size(), 2u);
  EXPECT_EQ(r.warnings[0], "t.csv: --degrees has no effect on quat-wxyz");
  EXPECT_EQ(r.warnings[1], "t.csv: --orthonormalize has no effect on quat-wxyz");
}

}  // namespace
