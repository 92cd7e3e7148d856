// Values that parse but mean nothing: angles of absurd magnitude in every
// angle format, and weights that are all zero.
#include "io_test_util.hpp"

namespace {

using iotest::error_of;
using iotest::parse;

void expect_at(const rotavg::io::InputError& e, long line, long column, const std::string& part) {
  EXPECT_EQ(e.file, "t.csv");
  EXPECT_EQ(e.line, line) << e.what();
  EXPECT_EQ(e.column, column) << e.what();
  EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
}

rotavg::io::ReadOptions euler(bool degrees) {
  rotavg::io::ReadOptions o;
  o.format = "euler-ZYX";
  o.degrees = degrees;
  return o;
}

TEST(ReadRefusals, EulerAnglesOfAbsurdMagnitude) {
  expect_at(error_of("a1,a2,a3\n0,1e300,0\n", euler(false)), 2, 3,
            "field 2 (a2): angle 1e+300 rad is too large");
  expect_at(error_of("0,0,0\n0.5, 0.5, -2e7\n", euler(false)), 2, 11, "field 3");
  expect_at(error_of("1e7 0 0\n", euler(false)), 1, 1, "field 1");
  // The limit is in radians: 1e8 degrees is beyond it, 5e7 degrees is not.
  expect_at(error_of("a1,a2,a3\n10,20,30\n1e8,0,0\n", euler(true)), 3, 1, "1e+08 deg");
  EXPECT_EQ(parse("5e7,0,0\n", euler(true)).set.size(), 1u);
  // Up to 1e6 rad is an angle, however wound up.
  EXPECT_EQ(parse("1e6,-1e6,999999.5\n", euler(false)).set.size(), 1u);
  expect_at(error_of("1000000.5,0,0\n", euler(false)), 1, 1, "limit 1e6 rad");
  rotavg::io::ReadOptions extrinsic = euler(false);
  extrinsic.format = "euler-xzx";
  expect_at(error_of("0,0,-1e300\n", extrinsic), 1, 5, "too large");
}

TEST(ReadRefusals, AxisAngleAndRotvecOfAbsurdMagnitude) {
  expect_at(error_of("ax,ay,az,angle\n0,0,1,0.5\n0,0,1,1e7\n"), 3, 7, "field 4 (angle)");
  expect_at(error_of("ax,ay,az,angle\n1e300,0,0,1e300\n"), 2, 11, "angle 1e+300");
  EXPECT_EQ(parse("ax,ay,az,angle\n1e300,1e300,0,0.5\n").set.size(), 1u);  // a huge axis is fine
  expect_at(error_of("rx,ry,rz\n1e150,0,0\n"), 2, 1, "rotation vector of length 1e+150");
  expect_at(error_of("rx,ry,rz\n0,1e200,1e200\n"), 2, 1, "rotation vector of length");
  expect_at(error_of("rx,ry,rz\n0,7e5,8e5\n"), 2, 1, "too large");  // length 1.06e6
  EXPECT_EQ(parse("rx,ry,rz\n0,6e5,8e5\n").set.size(), 1u);         // length exactly 1e6
  rotavg::io::ReadOptions deg;
  deg.degrees = true;
  expect_at(error_of("rx,ry,rz\n1e8,0,0\n", deg), 2, 1, "deg");
  EXPECT_EQ(parse("rx,ry,rz\n5e7,0,0\n", deg).set.size(), 1u);
}

TEST(ReadRefusals, AllZeroWeightsAreNamedAtTheWeightColumn) {
  rotavg::io::ReadOptions o;
  o.weights_column = "weight";
  const rotavg::io::InputError e = error_of("qw,qx,qy,qz,weight\n1,0,0,0,0\n0,1,0,0,0.0\n", o);
  expect_at(e, 1, 13, "every weight in column 'weight' is zero");
  EXPECT_EQ(std::string(e.what()).rfind("t.csv:1:13: ", 0), 0u) << e.what();
  o.weights_column = "1";
  expect_at(error_of("# weights first\n 0  0.1 0.2 0.3\n0 0 0 0\n", o), 2, 2, "zero");
  // One non-zero weight is enough.
  o.weights_column = "weight";
  const rotavg::io::ReadResult r = parse("qw,qx,qy,qz,weight\n1,0,0,0,0\n0,1,0,0,3\n", o);
  EXPECT_EQ(r.set.weights, (std::vector<double>{0.0, 3.0}));
}

}  // namespace
