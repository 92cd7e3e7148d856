// Every format reads back rotations written with Eigen's own conversions.
#include <cctype>

#include "io_test_util.hpp"
#include "rotavg/core/angles.hpp"

using rotavg::kPi;

namespace {

using iotest::angle_between;
using iotest::join;
using iotest::parse;
using iotest::Quat;

constexpr double kTol = 1e-12;

void expect_same(const std::vector<Quat>& want, const rotavg::RotationSet& got) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) {
    EXPECT_LT(angle_between(want[i], got.rotations[i]), kTol) << "row " << i;
    EXPECT_NEAR(got.rotations[i].norm(), 1.0, 1e-15);
  }
}

TEST(ReadFormats, QuatWxyzWithHeader) {
  const auto qs = iotest::random_rotations(20, 1);
  std::string text = "qw,qx,qy,qz\n";
  for (const Quat& q : qs) text += join({q.w(), q.x(), q.y(), q.z()}) + "\n";
  const auto r = parse(text);
  EXPECT_EQ(r.format, "quat-wxyz");
  expect_same(qs, r.set);
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_FALSE(r.set.weighted());
  EXPECT_TRUE(r.set.labels.empty());
}

TEST(ReadFormats, SeventeenDigitsRoundTripExactly) {
  // Unit quaternions printed with 17 digits come back as the very same doubles.
  const auto qs = iotest::random_rotations(200, 8);
  std::string text = "qw,qx,qy,qz\n";
  for (const Quat& q : qs) text += join({q.w(), q.x(), q.y(), q.z()}) + "\n";
  const auto r = parse(text);
  ASSERT_EQ(r.set.size(), qs.size());
  for (std::size_t i = 0; i < qs.size(); ++i)
    EXPECT_EQ(r.set.rotations[i].coeffs(), qs[i].coeffs());
}

TEST(ReadFormats, QuatXyzwByHeaderOrderAndByFormat) {
  const auto qs = iotest::random_rotations(10, 2);
  std::string rows;
  for (const Quat& q : qs) rows += join({q.x(), q.y(), q.z(), q.w()}) + "\n";
  const auto named = parse("x,y,z,w\n" + rows);
  EXPECT_EQ(named.format, "quat-xyzw");
  expect_same(qs, named.set);
  const auto positional = parse(rows, "quat-xyzw");
  EXPECT_EQ(positional.format, "quat-xyzw");
  expect_same(qs, positional.set);
}

TEST(ReadFormats, HeaderNamesDecideTheOrderWhateverTheFormatSays) {
  // Columns named qz,qw,qx,qy are read by name even in that order.
  const auto qs = iotest::random_rotations(5, 3);
  std::string text = "QZ, qW ,qx,qy\n";
  for (const Quat& q : qs) text += join({q.z(), q.w(), q.x(), q.y()}) + "\n";
  expect_same(qs, parse(text).set);
  expect_same(qs, parse(text, "quat-wxyz").set);
}

TEST(ReadFormats, MatrixRowMajor) {
  const auto qs = iotest::random_rotations(15, 4);
  std::string headerless, named = "r11,r12,r13,r21,r22,r23,r31,r32,r33\n";
  for (const Quat& q : qs) {
    const Eigen::Matrix3d m = q.toRotationMatrix();
    const std::string row =
        join({m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0), m(2, 1), m(2, 2)}) +
        "\n";
    headerless += row;
    named += row;
  }
  for (const std::string& text : {headerless, named}) {
    const auto r = parse(text);
    EXPECT_EQ(r.format, "matrix");
    expect_same(qs, r.set);
  }
}

TEST(ReadFormats, RotvecRadiansAndDegrees) {
  const auto qs = iotest::random_rotations(15, 5);
  std::string rad, deg;
  for (const Quat& q : qs) {
    const Eigen::AngleAxisd aa(q);
    const Eigen::Vector3d v = aa.axis() * aa.angle();
    rad += join({v.x(), v.y(), v.z()}) + "\n";
    const Eigen::Vector3d d = v * (180.0 / kPi);
    deg += join({d.x(), d.y(), d.z()}, " ") + "\n";
  }
  const auto r = parse(rad);
  EXPECT_EQ(r.format, "rotvec");
  expect_same(qs, r.set);
  rotavg::io::ReadOptions o;
  o.degrees = true;
  expect_same(qs, parse("rx ry rz\n" + deg, o).set);
}

TEST(ReadFormats, AxisAngleWithNonUnitAxis) {
  const auto qs = iotest::random_rotations(15, 6);
  std::string text = "ax\tay\taz\tangle\n", deg;
  for (const Quat& q : qs) {
    const Eigen::AngleAxisd aa(q);
    const Eigen::Vector3d a = aa.axis() * 2.5;
    text += join({a.x(), a.y(), a.z(), aa.angle()}, "\t") + "\n";
    deg += join({a.x(), a.y(), a.z(), aa.angle() * 180.0 / kPi}) + "\n";
  }
  const auto r = parse(text);
  EXPECT_EQ(r.format, "axis-angle");
  expect_same(qs, r.set);
  rotavg::io::ReadOptions o;
  o.format = "axis-angle";
  o.degrees = true;
  expect_same(qs, parse(deg, o).set);
}

Eigen::Matrix3d elementary(char axis, double angle) {
  const int i = std::tolower(axis) - 'x';
  return Eigen::AngleAxisd(angle, Eigen::Vector3d::Unit(i)).toRotationMatrix();
}

// All 24 Euler formats against R = R1(a) R2(b) R3(c) (intrinsic, upper case)
// or R = R3(c) R2(b) R1(a) (extrinsic, lower case), in degrees and radians.
TEST(ReadFormats, EveryEulerSequence) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  int tested = 0;
  for (const std::string& format : rotavg::io::supported_formats()) {
    if (format.rfind("euler-", 0) != 0) continue;
    const std::string seq = format.substr(6);
    const bool intrinsic = std::isupper(static_cast<unsigned char>(seq[0]));
    std::vector<Quat> want;
    std::string rad = "a1,a2,a3\n", deg;
    for (int k = 0; k < 8; ++k) {
      const double a = u(rng), b = u(rng) / 2.0, c = u(rng);
      const Eigen::Matrix3d m =
          intrinsic ? Eigen::Matrix3d(elementary(seq[0], a) * elementary(seq[1], b) *
                                      elementary(seq[2], c))
                    : Eigen::Matrix3d(elementary(seq[2], c) * elementary(seq[1], b) *
                                      elementary(seq[0], a));
      want.push_back(Quat(m));
      rad += join({a, b, c}) + "\n";
      const double s = 180.0 / kPi;
      deg += join({a * s, b * s, c * s}, "  ") + "\n";
    }
    const auto r = parse(rad, format);
    EXPECT_EQ(r.format, format);
    expect_same(want, r.set);
    rotavg::io::ReadOptions o;
    o.format = format;
    o.degrees = true;
    expect_same(want, parse(deg, o).set);
    ++tested;
  }
  EXPECT_EQ(tested, 24);
}

TEST(ReadFormats, SupportedFormatsListsEachOnce) {
  const auto formats = rotavg::io::supported_formats();
  EXPECT_EQ(formats.size(), 30u);
  EXPECT_EQ(formats.front(), "auto");
  for (const char* f : {"matrix", "quat-wxyz", "quat-xyzw", "rotvec", "axis-angle", "euler-ZYX",
                        "euler-zyx", "euler-ZXZ", "euler-xyx"}) {
    EXPECT_EQ(std::count(formats.begin(), formats.end(), f), 1) << f;
  }
}

TEST(ReadFormats, TextDialects) {
  // Comments, blank lines, CRLF, a byte order mark, quoted names, '+' signs,
  // trailing comments, tabs and runs of blanks all read the same rotation.
  const Quat q = Quat(0.5, 0.5, -0.5, 0.5);
  const std::vector<std::string> texts = {
      "qw,qx,qy,qz\n0.5,0.5,-0.5,0.5\n",
      "# made by hand\n\n  qw , qx , qy , qz  \n\n0.5 , 0.5 ,-0.5, 0.5 # trailing\n# end\n",
      "qw,qx,qy,qz\r\n0.5,0.5,-0.5,0.5\r\n",
      "\xEF\xBB\xBFqw,qx,qy,qz\n0.5,0.5,-0.5,0.5",
      "\"qw\",\"qx\",\"qy\",\"qz\"\n\"0.5\",+0.5,-0.5,+5e-1\n",
      "qw\tqx\tqy\tqz\n0.5\t0.5\t-0.5\t0.5\n",
      "   qw   qx qy\tqz\n  0.5   0.5 \t -0.5 0.5   \n",
  };
  for (const std::string& text : texts) {
    const auto r = parse(text);
    ASSERT_EQ(r.set.size(), 1u) << text;
    EXPECT_LT(angle_between(q, r.set.rotations[0]), kTol) << text;
    EXPECT_TRUE(r.warnings.empty()) << text;
  }
}

}  // namespace
