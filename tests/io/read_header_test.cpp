// Whether the first content line is a header: only when its fields look like
// names. A first row with a typo is a data row whose bad field is an error.
#include "io_test_util.hpp"

namespace {

using iotest::error_of;
using iotest::parse;

void expect_at(const rotavg::io::InputError& e, long line, long column, const std::string& part) {
  EXPECT_EQ(e.line, line) << e.what();
  EXPECT_EQ(e.column, column) << e.what();
  EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
}

TEST(ReadHeader, FirstRowWithATypoIsAnErrorAtItsField) {
  expect_at(error_of("1O,0,0\n0,0,0.1\n"), 1, 1, "malformed number '1O' in field 1");
  expect_at(error_of("0.1,0.2,O.3\n0,0,0.1\n"), 1, 9, "'O.3' in field 3");
  expect_at(error_of("1,0,0,O\n1,0,0,0\n", "quat-wxyz"), 1, 7, "'O'");
  expect_at(error_of("0 1O 0\n0 0 0\n"), 1, 3, "'1O'");
  expect_at(error_of("# a comment\n\n0\t1x\t0\n0\t0\t0\n"), 3, 3, "'1x'");
  // Four columns, no --format: the typo is named before the format question.
  expect_at(error_of("1,0,0,0x\n1,0,0,0\n"), 1, 7, "'0x'");
  // The only row: an error, not "empty input".
  expect_at(error_of("1,0,0,0,1,0,0,0,l\n"), 1, 17, "'l'");
}

TEST(ReadHeader, TextInTheFirstColumnOfAHeaderlessFileNeedsLabel) {
  const std::string text = "a,1,0,0,0\nb,0,1,0,0\n";
  const rotavg::io::InputError e = error_of(text, "quat-wxyz");
  expect_at(e, 1, 1, "malformed number 'a' in field 1");
  EXPECT_NE(e.message.find("--label 1"), std::string::npos) << e.what();
  rotavg::io::ReadOptions o;
  o.format = "quat-wxyz";
  o.label_column = "1";
  const rotavg::io::ReadResult r = parse(text, o);
  ASSERT_EQ(r.set.size(), 2u);
  EXPECT_EQ(r.set.labels, (std::vector<std::string>{"a", "b"}));
}

TEST(ReadHeader, NamesMakeAHeader) {
  EXPECT_EQ(parse("up,down,left\n1,2,3\n").set.size(), 1u);  // no field is a number
  // Euler angles named without a sequence: a header, whose format must be given.
  EXPECT_THROW(parse("roll,pitch,yaw\n1,2,3\n"), rotavg::io::FormatNeeded);
  EXPECT_EQ(parse("Qw, QX ,qy,qz\n1,0,0,0\n").format, "quat-wxyz");  // known, any case
  // Known names make a header even with a number among them.
  const rotavg::io::ReadResult r = parse("rx,ry,rz,5\n0.1,0,0,7\n0,0.2,0,8\n");
  EXPECT_EQ(r.format, "rotvec");
  EXPECT_EQ(r.set.size(), 2u);
  // A column the options name counts as known.
  rotavg::io::ReadOptions o;
  o.weights_column = "mass";
  o.format = "rotvec";
  const rotavg::io::ReadResult w = parse("1,2,3,mass\n0.1,0,0,2\n", o);
  EXPECT_EQ(w.set.size(), 1u);
  EXPECT_EQ(w.set.weights, std::vector<double>{2.0});
  // Numbers only, NaN included, make a data row.
  expect_at(error_of("nan,0,0\n"), 1, 1, "not a finite number");
}

TEST(ReadHeader, DuplicateNamesAreRefusedAtTheSecond) {
  expect_at(error_of("qw,qx,qy,qz,qx\n1,0,0,0,0\n"), 1, 13,
            "duplicate column name 'qx' (also column 2)");
  expect_at(error_of("# c\nQW,qx,qy,qz,qw\n1,0,0,0,1\n"), 2, 13, "duplicate column name 'qw'");
  expect_at(error_of("label,rx,ry,rz,LABEL\nx,0,0,0,y\n"), 1, 16, "duplicate");
  expect_at(error_of("rx ry rz weight weight\n0 0 0 1 1\n"), 1, 17, "'weight' (also column 4)");
  // Empty names are not names: no duplicate.
  EXPECT_EQ(parse("qw,qx,qy,qz,,\n1,0,0,0,,\n").set.size(), 1u);
}

}  // namespace
