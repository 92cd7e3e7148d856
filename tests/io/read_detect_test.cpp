// Format detection from header names and column counts.
#include "io_test_util.hpp"
#include "rotavg/core/angles.hpp"

using rotavg::kPi;

namespace {

using iotest::error_of;
using iotest::parse;

TEST(ReadDetect, FromHeaderNames) {
  EXPECT_EQ(parse("r11,r12,r13,r21,r22,r23,r31,r32,r33\n1,0,0,0,1,0,0,0,1\n").format, "matrix");
  EXPECT_EQ(parse("qw,qx,qy,qz\n1,0,0,0\n").format, "quat-wxyz");
  EXPECT_EQ(parse("w,x,y,z\n1,0,0,0\n").format, "quat-wxyz");
  EXPECT_EQ(parse("qx,qy,qz,qw\n0,0,0,1\n").format, "quat-xyzw");
  EXPECT_EQ(parse("rx,ry,rz\n0,0,0\n").format, "rotvec");
  EXPECT_EQ(parse("ax,ay,az,angle\n1,0,0,0\n").format, "axis-angle");
}

TEST(ReadDetect, FromColumnCountWithoutHeader) {
  EXPECT_EQ(parse("1 0 0 0 1 0 0 0 1\n").format, "matrix");
  EXPECT_EQ(parse("0.1 0.2 0.3\n").format, "rotvec");
}

TEST(ReadDetect, FourColumnsWithoutHeaderAskForFormat) {
  const auto e = error_of("# four numbers\n1,0,0,0\n0,1,0,0\n");
  EXPECT_EQ(e.line, 2);
  EXPECT_NE(e.message.find("--format"), std::string::npos) << e.what();
  EXPECT_NE(e.message.find("quat-wxyz"), std::string::npos) << e.what();
  EXPECT_NE(e.message.find("axis-angle"), std::string::npos) << e.what();
  // The same data with a format given reads.
  EXPECT_EQ(parse("1,0,0,0\n0,1,0,0\n", "quat-wxyz").set.size(), 2u);
}

TEST(ReadDetect, OtherColumnCountsAskForFormat) {
  const auto e = error_of("1,2,3,4,5\n");
  EXPECT_NE(e.message.find("--format"), std::string::npos) << e.what();
  EXPECT_EQ(e.line, 1);
}

TEST(ReadDetect, EulerNamesNeedTheSequence) {
  const auto e = error_of("a1,a2,a3\n0.1,0.2,0.3\n");
  EXPECT_NE(e.message.find("euler-"), std::string::npos) << e.what();
  EXPECT_EQ(parse("a1,a2,a3\n0.1,0.2,0.3\n", "euler-ZYX").format, "euler-ZYX");
}

TEST(ReadDetect, ExtraAndUnknownColumnsWithAHeader) {
  // Named columns are found among others; unknown columns are skipped.
  const auto r = parse("frame,qw,qx,qy,qz,weight,note\n1,1,0,0,0,2,a\n2,0,1,0,0,3,b\n");
  EXPECT_EQ(r.format, "quat-wxyz");
  ASSERT_EQ(r.set.size(), 2u);
  EXPECT_NEAR(r.set.rotations[1].x(), 1.0, 1e-15);
  // A column named `weight` is the weights (ReadOptions::weights_column "none" ignores it).
  EXPECT_EQ(r.set.weights, (std::vector<double>{2.0, 3.0}));
  // Unknown names: the remaining columns by position (weight/label/time aside).
  const auto pos = parse("time,a,b,c\n0.0,0.1,0.2,0.3\n");
  EXPECT_EQ(pos.format, "rotvec");
  ASSERT_EQ(pos.set.labels.size(), 1u);
  EXPECT_EQ(pos.set.labels[0], "0.0");
}

TEST(ReadDetect, GivenFormatWithUnnamedColumnsReadsByPosition) {
  const auto r = parse("c1,c2,c3,c4\n0,0,0,1\n", "quat-xyzw");
  ASSERT_EQ(r.set.size(), 1u);
  EXPECT_NEAR(r.set.rotations[0].w(), 1.0, 1e-15);
  const auto e = error_of("c1,c2,c3\n0,0,1\n", "quat-wxyz");
  EXPECT_NE(e.message.find("needs 4"), std::string::npos) << e.what();
}

TEST(ReadDetect, FormatNamesAreCaseInsensitiveButEulerCaseMatters) {
  EXPECT_EQ(parse("1,0,0,0\n", "QUAT-WXYZ").format, "quat-wxyz");
  // Rx(pi/2) as intrinsic XYZ or extrinsic xyz: the same for one non-zero angle.
  const double h = kPi / 2;
  const auto in = parse(iotest::join({h, h, 0}) + "\n", "euler-XYZ");
  const auto ex = parse(iotest::join({h, h, 0}) + "\n", "euler-xyz");
  // Intrinsic X then Y differs from extrinsic x then y.
  EXPECT_GT(iotest::angle_between(in.set.rotations[0], ex.set.rotations[0]), 0.5);
  const auto bad = error_of("1,2,3\n", "euler-XyZ");
  EXPECT_NE(bad.message.find("unknown format"), std::string::npos) << bad.what();
}

}  // namespace
