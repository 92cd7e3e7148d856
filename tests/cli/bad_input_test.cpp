// Bad input: exit code 2, a message naming file, line and column where they apply, and
// nothing on stdout (so a script never mistakes an error for a result).
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <regex>
#include <tuple>

#include "run_rotavg.hpp"

namespace rotavg::cli_test {
namespace {

struct BadCase {
  const char* name;     // also the file name
  std::string content;  // the file's bytes
  std::string where;    // regex the message must contain; "FILE" stands for the path
  std::vector<std::string> extra_args;
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.name; }

std::string quat_file(const std::string& bad_row) { return "qw,qx,qy,qz\n1,0,0,0\n" + bad_row; }
const std::string kIdentity = "1,0,0,0,1,0,0,0,1\n";

std::string repeat(const std::string& s, int n) {
  std::string out;
  for (int i = 0; i < n; ++i) out += s;
  return out;
}

std::vector<BadCase> bad_cases() {
  return {
      // Columns are 1-based character positions of the offending field.
      {"malformed", quat_file("1,0,abc,0\n"), "FILE:3:5:", {}},
      {"wrong_columns", quat_file("1,0,0\n"), "FILE:3:[0-9]+:", {}},
      {"too_many_columns", quat_file("1,0,0,0,0\n"), "FILE:3:[0-9]+:", {}},
      {"nan", quat_file("1,nan,0,0\n"), "FILE:3:3:", {}},
      {"inf", quat_file("1,0,inf,0\n"), "FILE:3:5:", {}},
      {"overflow", quat_file("1,0,1e400,0\n"), "FILE:3:5:", {}},
      {"zero_quaternion", quat_file("0,0,0,0\n"), "FILE:3:[0-9]+:", {}},
      {"non_unit_quaternion", quat_file("1.000002,0,0,0\n"), "FILE:3:[0-9]+:", {}},
      {"non_orthonormal", kIdentity + "1,0,0,0,1.01,0,0,0,1\n", "FILE:2:[0-9]+:", {}},
      {"improper", kIdentity + "1,0,0,0,1,0,0,0,-1\n", "FILE:2:[0-9]+:", {}},
      {"empty", "", "FILE", {}},
      {"header_only", "qw,qx,qy,qz\n", "FILE", {}},
      {"comment_only", "# nothing\n# here\n", "FILE", {}},
      {"four_columns_no_header", "1,0,0,0\n1,0,0,0\n", "FILE.*--format", {}},
      {"negative_weight",
       "qw,qx,qy,qz,weight\n1,0,0,0,1\n1,0,0,0,-1\n",
       "FILE:3:9:",
       {"--weights", "weight"}},
      {"nan_weight",
       "qw,qx,qy,qz,weight\n1,0,0,0,1\n1,0,0,0,nan\n",
       "FILE:3:9:",
       {"--weights", "weight"}},
      {"no_such_weight_column", quat_file(""), "FILE.*nosuch", {"--weights", "nosuch"}},
      // A first line with numbers is a data row, not a header to drop.
      {"typo_in_first_row", "0.1,1O,0.2\n0.1,0.2,0.3\n", "FILE:1:5: malformed number '1O'", {}},
      {"typo_in_first_row_quat",
       "1,0,0,O\n1,0,0,0\n",
       "FILE:1:7: malformed number 'O'",
       {"--format", "quat-wxyz"}},
      {"text_label_without_header",
       "a,1,0,0,0\nb,0,1,0,0\n",
       "FILE:1:1: malformed number 'a'.*--label 1",
       {"--format", "quat-wxyz"}},
      {"duplicate_header_name",
       "qw,qx,qy,qz,QX\n1,0,0,0,0\n",
       "FILE:1:13: duplicate column name 'QX'",
       {}},
      {"duplicate_weight_name",
       "rx,ry,rz,weight,weight\n0,0,0,1,1\n",
       "FILE:1:17: duplicate column name",
       {"--weights", "weight"}},
      // Angles of absurd magnitude, in every angle format.
      {"euler_1e300",
       "a1,a2,a3\n0,1e300,0\n",
       "FILE:2:3: field 2 \\(a2\\): angle 1e\\+300 rad is too large",
       {"--format", "euler-ZYX"}},
      {"euler_degrees_1e8",
       "10,20,30\n1e8,0,0\n",
       "FILE:2:1: .*deg",
       {"--format", "euler-zyx", "--degrees"}},
      {"axis_angle_1e7", "ax,ay,az,angle\n0,0,1,1e7\n", "FILE:2:7: field 4 \\(angle\\)", {}},
      {"rotvec_1e150", "rx,ry,rz\n1e150,0,0\n", "FILE:2:1: rotation vector of length", {}},
      // All-zero weights: where the weight column is.
      {"all_zero_weights",
       "qw,qx,qy,qz,weight\n1,0,0,0,0\n1,0,0,0,0\n",
       "FILE:1:13: every weight in column 'weight' is zero",
       {"--weights", "weight"}},
      {"all_zero_weights_numbered",
       "0 0.1 0.2 0.3\n0 0 0 0\n",
       "FILE:1:1: every weight",
       {"--weights", "1"}},
      // Binary anywhere: beyond the first 64 KiB, in comments.
      {"nul_in_comment_after_64k",
       quat_file(repeat("1,0,0,0\n", 20000) + std::string("# a\0b\n", 6)),
       "FILE:20003:4: binary data \\(NUL byte\\)",
       {}},
      {"invalid_utf8_after_64k",
       quat_file(repeat("1,0,0,0\n", 20000) + "1,0,0,0 # caf\xe9\n"),
       "FILE:20003:14: binary data \\(invalid UTF-8\\)",
       {}},
      {"utf16", std::string("\xff\xfeq\0w\0", 6), "FILE:1:1: UTF-16", {}},
  };
}

std::string escape_regex(const std::string& s) {
  return std::regex_replace(s, std::regex(R"([.^$|()\[\]{}*+?\\])"), R"(\$&)");
}

void expect_rejected(const RunResult& r, const std::string& pattern) {
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(r.signal, 0);
  EXPECT_TRUE(r.out.empty()) << "stdout: " << r.out;
  EXPECT_TRUE(std::regex_search(r.err, std::regex(pattern)))
      << "want /" << pattern << "/ in " << r.err;
}

class CliBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(CliBadInput, Exits2WithLocation) {
  const BadCase& c = GetParam();
  TempDir dir;
  const std::string path = dir.write(std::string(c.name) + ".csv", c.content);
  std::vector<std::string> args{"average", path};
  args.insert(args.end(), c.extra_args.begin(), c.extra_args.end());
  const std::string pattern = std::regex_replace(c.where, std::regex("FILE"), escape_regex(path));
  expect_rejected(run_rotavg(args), pattern);
}

INSTANTIATE_TEST_SUITE_P(Files, CliBadInput, ::testing::ValuesIn(bad_cases()),
                         [](const auto& info) { return std::string(info.param.name); });

std::string junk_bytes() {
  std::mt19937 gen(7);
  std::string bytes;
  for (int i = 0; i < 4096; ++i) bytes += static_cast<char>(gen() & 0xff);
  bytes[10] = bytes[100] = bytes[1000] = '\0';
  return bytes;
}

TEST(CliBadInputMisc, BinaryJunkFromFileAndStdin) {
  TempDir dir;
  const std::string path = dir.write("junk.bin", junk_bytes());
  expect_rejected(run_rotavg({"average", path}), escape_regex(path));
  expect_rejected(run_rotavg({"average", "-"}, path), "stdin");
  // Text that turns binary after a valid row.
  const std::string nul = dir.write("nul.csv", std::string("0,0,0.1\n0,\0,0\n", 14));
  expect_rejected(run_rotavg({"average", nul}), escape_regex(nul) + ":2:");
}

TEST(CliBadInputMisc, MissingFileAndDirectory) {
  TempDir dir;
  const std::string missing = (dir.path() / "no-such.csv").string();
  expect_rejected(run_rotavg({"average", missing}),
                  escape_regex(missing) + ": cannot open: No such file");
  const std::string folder = dir.path().string();
  expect_rejected(run_rotavg({"average", folder}), escape_regex(folder) + ": is a directory");
}

// Endless devices end with exit 2 at their first block, not out of memory.
TEST(CliBadInputMisc, EndlessDevices) {
  expect_rejected(run_rotavg({"average", "/dev/zero"}),
                  "^rotavg: /dev/zero:1:1: binary data \\(NUL byte\\), not a text table\n$");
  expect_rejected(run_rotavg({"average", "/dev/urandom"}), "^rotavg: /dev/urandom:[0-9]+:");
  expect_rejected(run_rotavg({"average", "-"}, "/dev/zero"), "^rotavg: <stdin>:1:1: binary data");
}

// Through a real pipe: a line without end is refused once it passes 64 KiB,
// junk after good rows at its line, and good data still reads.
TEST(CliBadInputMisc, PipedInput) {
  const auto run_shell = [](const std::string& producer) {
    const std::string cmd = producer + " | " + ROTAVG_EXE + " average - --methods rva 2>&1";
    const RunResult r = test_support::run_shell(cmd, RunOptions().through_pipes());
    return std::make_pair(r.exit_code, r.out);
  };
  auto [code, out] = run_shell("head -c 50000000 /dev/zero | tr '\\0' 1");
  EXPECT_EQ(code, 2) << out;
  EXPECT_EQ(out, "rotavg: <stdin>:1:65537: line longer than 65536 bytes: not a rotation table\n");
  std::tie(code, out) =
      run_shell("(printf 'rx,ry,rz\\n0,0,0.1\\n'; head -c 1000000 /dev/zero | tr '\\0' '\\377')");
  EXPECT_EQ(code, 2) << out;
  EXPECT_TRUE(
      std::regex_search(out, std::regex("^rotavg: <stdin>:3:1: binary data \\(invalid UTF-8\\)")))
      << out;
  std::tie(code, out) = run_shell("cat " + dataset("case1.csv"));
  EXPECT_EQ(code, 0) << out;
  EXPECT_NE(out.find("-: 50 rotations, format quat-wxyz"), std::string::npos) << out;
}

TEST(CliBadInputMisc, UnknownFormatIsNamed) {
  expect_rejected(run_rotavg({"average", dataset("case1.csv"), "--format", "quaternion"}),
                  "quaternion");
}

TEST(CliBadInputMisc, AllZeroWeights) {
  TempDir dir;
  const std::string path = dir.write("z.csv", "qw,qx,qy,qz,weight\n1,0,0,0,0\n1,0,0,0,0\n");
  expect_rejected(run_rotavg({"average", path, "--weights", "weight"}),
                  escape_regex(path) + ":1:13: every weight in column 'weight' is zero");
}

// Within 1e-6 of unit length: normalised, with a warning that says where.
TEST(CliBadInputMisc, NearlyUnitQuaternionIsNormalisedWithAWarning) {
  TempDir dir;
  const std::string path = dir.write("near.csv", quat_file("1.0000004,0,0,0\n"));
  const RunResult r = run_rotavg({"average", path, "--methods", "qaa"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("warning"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(path + ":3:"), std::string::npos) << r.err;
  EXPECT_NE(r.out.find("qaa"), std::string::npos) << r.out;
}

// --orthonormalize accepts what the strict reader refuses.
TEST(CliBadInputMisc, OrthonormalizeAcceptsANoisyMatrix) {
  TempDir dir;
  const std::string path = dir.write("m.csv", kIdentity + "1,0,0,0,1.01,0,0,0,1\n");
  const RunResult r = run_rotavg({"average", path, "--orthonormalize", "--methods", "eu-svd"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("eu-svd"), std::string::npos) << r.out;
}

// A header that names none of the known columns: `roll,pitch,yaw` in degrees must not be
// averaged as a rotation vector in radians without a word. Either refused (exit 2, asking
// for --format) or read by position with a warning on stderr that says how and points to
// --format (tests/io/read_detect_test.cpp fixes the by-position reading of `time,a,b,c`).
TEST(CliBadInputMisc, UnknownThreeColumnHeaderIsNotReadSilently) {
  TempDir dir;
  const std::string path = dir.write("rpy.csv", "roll,pitch,yaw\n10,20,30\n12,18,33\n");
  const RunResult r = run_rotavg({"average", path});
  if (r.exit_code == 2) {
    expect_rejected(r, escape_regex(path) + ".*--format");
  } else {
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_TRUE(std::regex_search(r.err, std::regex("warning.*rotvec.*--format")))
        << "no warning that roll,pitch,yaw were read as a rotation vector: " << r.err;
  }
}

// Euler angles named without a sequence (yaw, pitch, roll; phi, theta, psi; with a unit
// after the word) are refused, naming --format euler-..., as the window's format dialog
// asks (tests/widgets/format_dialog_test.cpp); a sequence given reads them. Names that
// repeat one word (phi1, phi2, phi3) or are none (a, b, c) stay a rotation vector.
TEST(CliBadInputMisc, EulerNamesWithoutASequenceAreRefused) {
  TempDir dir;
  for (const char* header :
       {"yaw,pitch,roll", "Roll,Pitch,Yaw", "yaw_deg,pitch_deg,roll_deg", "phi,theta,psi"}) {
    SCOPED_TRACE(header);
    const std::string path = dir.write("e.csv", std::string(header) + "\n10,20,30\n12,18,33\n");
    expect_rejected(run_rotavg({"average", path}),
                    escape_regex(path) + ":1:.*Euler angles.*--format euler-");
    const RunResult given = run_rotavg({"average", path, "--format", "euler-ZYX", "--degrees"});
    EXPECT_EQ(given.exit_code, 0) << given.err;
  }
  for (const char* header : {"phi1,phi2,phi3", "a,b,c"}) {
    SCOPED_TRACE(header);
    const std::string path = dir.write("v.csv", std::string(header) + "\n0.1,0.2,0.3\n0,0,0.1\n");
    const RunResult r = run_rotavg({"average", path});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(r.err.find("read as rotvec"), std::string::npos) << r.err;
  }
}

// --weights naming a rotation component must not turn the rest into another format.
TEST(CliBadInputMisc, WeightsOnARotationColumnIsRefused) {
  TempDir dir;
  const std::string path = dir.write("w.csv", "qw,qx,qy,qz,weight\n1,0,0,0,1\n1,0,0,0,2\n");
  for (const char* col : {"qw", "1"}) {
    SCOPED_TRACE(col);
    expect_rejected(run_rotavg({"average", path, "--weights", col}), escape_regex(path));
  }
}

TEST(CliBadInputMisc, EmptyFieldAndTrailingSeparator) {
  TempDir dir;
  const std::string empty = dir.write("e.csv", quat_file("1,0,,0\n"));
  expect_rejected(run_rotavg({"average", empty}), escape_regex(empty) + ":3:5:");
  const std::string trailing = dir.write("t.csv", quat_file("1,0,0,0,\n"));
  expect_rejected(run_rotavg({"average", trailing}), escape_regex(trailing) + ":3:[0-9]+:");
}

}  // namespace
}  // namespace rotavg::cli_test
