// Every kind of bad input names its file, line and column.
#include "io_test_util.hpp"

namespace {

using iotest::error_of;

const char* kHead = "qw,qx,qy,qz\n";

void expect_at(const rotavg::io::InputError& e, long line, long column, const std::string& part) {
  EXPECT_EQ(e.file, "t.csv");
  EXPECT_EQ(e.line, line) << e.what();
  EXPECT_EQ(e.column, column) << e.what();
  EXPECT_NE(e.message.find(part), std::string::npos) << e.what();
  const std::string prefix =
      "t.csv" +
      (line ? ":" + std::to_string(line) + (column ? ":" + std::to_string(column) : "")
            : std::string()) +
      ": ";
  EXPECT_EQ(std::string(e.what()), prefix + e.message);
}

TEST(ReadErrors, MalformedNumber) {
  expect_at(error_of(std::string(kHead) + "1,0,0,0\n1,0,x1,0\n"), 3, 5, "malformed number 'x1'");
  expect_at(error_of(std::string(kHead) + "1,0,0,0.5.5\n"), 2, 7, "field 4 (qz)");
  expect_at(error_of(std::string(kHead) + "1,0,1e,0\n"), 2, 5, "'1e'");
  expect_at(error_of(std::string(kHead) + "1, 0 0 ,0,0\n"), 2, 4, "'0 0'");
  expect_at(error_of("1 0 0 0 1 0 0 0 1\n1 0 0 0 1 0 0 0 1x\n"), 2, 17, "malformed number '1x'");
  expect_at(error_of(std::string(kHead) + "1,,0,0\n"), 2, 3, "missing number in field 2 (qx)");
}

TEST(ReadErrors, WrongFieldCount) {
  expect_at(error_of(std::string(kHead) + "1,0,0,0\n1,0,0\n"), 3, 6, "expected 4 fields");
  expect_at(error_of(std::string(kHead) + "1,0,0\n"), 2, 6, "found 3");
  expect_at(error_of(std::string(kHead) + "1,0,0,0,7,8\n"), 2, 9, "found 6");
  expect_at(error_of("0 0 0\n0 0 0 0\n"), 2, 7, "expected 3 fields");
  expect_at(error_of("0 0 0 # fine\n0 0 # short\n"), 2, 5, "found 2");
}

TEST(ReadErrors, NonFiniteNumbers) {
  expect_at(error_of(std::string(kHead) + "1,nan,0,0\n"), 2, 3, "not a finite number 'nan'");
  expect_at(error_of(std::string(kHead) + "1,0,-inf,0\n"), 2, 5, "not a finite number");
  expect_at(error_of(std::string(kHead) + "1,0,0,1e999\n"), 2, 7, "not a finite number '1e999'");
}

TEST(ReadErrors, QuaternionsMustBeUnit) {
  expect_at(error_of(std::string(kHead) + "0,0,0,0\n"), 2, 1, "zero quaternion");
  expect_at(error_of(std::string(kHead) + "1,0,0,0\n  2,0,0,0\n"), 3, 3, "norm 2 is not 1");
  expect_at(error_of(std::string(kHead) + "1.00001,0,0,0\n"), 2, 1, "tolerance 1e-6");
  // Read by name: the position is that of the first rotation column.
  expect_at(error_of("label,qw,qx,qy,qz\nx,0.5,0,0,0\n"), 2, 3, "is not 1");
}

TEST(ReadErrors, MatricesMustBeProperRotations) {
  expect_at(error_of("1,0,0,0,1,0,0,0,-1\n"), 1, 1, "improper");
  expect_at(error_of("1,0,0,0,1,0,0,0,1\n1,0.01,0,0,1,0,0,0,1\n"), 2, 1, "not orthonormal");
  expect_at(error_of("0,0,0,0,0,0,0,0,0\n"), 1, 1, "det 0");
  expect_at(error_of("1,0,0,0,1,0,0,0,1\n1e300,0,0,0,1e300,0,0,0,1e300\n"), 2, 1,
            "not orthonormal");
}

TEST(ReadErrors, AxisAngleNeedsAnAxis) {
  expect_at(error_of("0,0,0,1\n", "axis-angle"), 1, 1, "zero axis");
}

TEST(ReadErrors, EmptyInput) {
  for (const std::string& text :
       {std::string(), std::string("\n\n  \n"), std::string("# only a comment\n"),
        std::string(kHead), std::string(kHead) + "# nothing\n\n"}) {
    expect_at(error_of(text), 0, 0, "empty input");
  }
}

TEST(ReadErrors, BinaryJunk) {
  expect_at(error_of(std::string("qw,qx\nab\0cd", 11)), 2, 3, "binary data (NUL byte)");
  expect_at(error_of("1,0,0\n\xff\xfe\n"), 2, 1, "binary data (invalid UTF-8)");
  expect_at(error_of("\xc0\xaf"), 1, 1, "invalid UTF-8");  // overlong '/'
  expect_at(error_of(std::string("\xff\xfeq\0w\0", 6)), 1, 1, "UTF-16");
  expect_at(error_of("0,0,0\n0,0,\xe2\x82"), 2, 5, "invalid UTF-8");  // cut short
}

TEST(ReadErrors, HugeLines) {
  const std::string pad(70000, ' ');
  expect_at(error_of(std::string(kHead) + "1,0,0,0" + pad + "\n"), 2, 65537, "line longer than");
  expect_at(error_of("qw,qx,qy,qz" + pad + "\n1,0,0,0\n"), 1, 65537, "line longer than");
  // Comment lines too: no table has them.
  expect_at(error_of("#" + std::string(100000, 'c') + "\n" + kHead + "1,0,0,0\n"), 1, 65537,
            "line longer than");
  expect_at(error_of(std::string(kHead) + "1,0,0,0\n#" + pad + "\n"), 3, 65537, "line longer than");
  expect_at(error_of(std::string(kHead) + "1,0,0,0\n" + pad + "\n1,0,0,0\n"), 3, 65537,
            "line longer than");
}

TEST(ReadErrors, BadWeights) {
  rotavg::io::ReadOptions o;
  o.weights_column = "w8";
  const std::string head = "qw,qx,qy,qz,w8\n";
  expect_at(error_of(head + "1,0,0,0,1\n1,0,0,0,-2\n", o), 3, 9, "negative weight -2");
  expect_at(error_of(head + "1,0,0,0,nan\n", o), 2, 9, "not a finite number");
  o.weights_column = "mass";
  expect_at(error_of(head + "1,0,0,0,1\n", o), 1, 0, "no such column");
  expect_at(error_of("1,0,0,0,1\n", o), 1, 0, "no header");
  o.weights_column = "9";
  expect_at(error_of(head + "1,0,0,0,1\n", o), 1, 0, "the file has 5 columns");
}

TEST(ReadErrors, QuotesAndLabels) {
  rotavg::io::ReadOptions o;
  o.label_column = "label";
  expect_at(error_of("label,qw,qx,qy,qz\n\"open,1,0,0,0\n", o), 2, 1, "unterminated quote");
  expect_at(error_of("label,qw,qx,qy,qz\n\"a\"b,1,0,0,0\n", o), 2, 4, "after a quoted field");
  expect_at(error_of("label,qw,qx,qy,qz\na\x01,1,0,0,0\n", o), 2, 1, "control character");
}

TEST(ReadErrors, UnknownFormat) {
  const auto e = error_of("1,0,0,0\n", "quaternion");
  expect_at(e, 0, 0, "unknown format 'quaternion'");
}

TEST(ReadErrors, FilesThatCannotBeRead) {
  try {
    rotavg::io::read_rotations("/nonexistent/dir/x.csv");
    ADD_FAILURE() << "no error";
  } catch (const rotavg::io::InputError& e) {
    EXPECT_EQ(e.file, "/nonexistent/dir/x.csv");
    EXPECT_EQ(e.line, 0);
    EXPECT_NE(std::string(e.what()).find("cannot open"), std::string::npos) << e.what();
  }
  iotest::TempDir dir;
  try {
    rotavg::io::read_rotations(dir.path(""));
    ADD_FAILURE() << "no error";
  } catch (const rotavg::io::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("directory"), std::string::npos) << e.what();
  }
  const std::string empty = dir.write("empty.csv", "");
  try {
    rotavg::io::read_rotations(empty);
    ADD_FAILURE() << "no error";
  } catch (const rotavg::io::InputError& e) {
    EXPECT_EQ(std::string(e.what()), empty + ": empty input (no data rows)");
  }
}

}  // namespace
