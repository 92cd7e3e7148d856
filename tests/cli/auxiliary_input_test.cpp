// Files read beside the data set, and data the text reader cannot take, end
// with exit 2 and FILE[:LINE:COLUMN] at once: an --expect file from a device
// (/dev/zero: its first block), one too large to be a results document, a
// number no double holds in it, a PNG to compare from a device or beyond the
// size of any figure, and a quoted label over two lines.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "run_rotavg.hpp"

namespace rotavg::cli_test {
namespace {

const std::string kExpected = "expected the output of `rotavg average --json`";

// `bytes` long, all zeros but `head`: sparse, so that it costs nothing.
std::string sparse_file(const TempDir& dir, const std::string& name, const std::string& head,
                        std::uintmax_t bytes) {
  const std::string path = dir.write(name, head);
  std::filesystem::resize_file(path, bytes);
  return path;
}

TEST(AuxiliaryInput, AnExpectFileIsBoundedReadAsItArrivesAndLocated) {
  TempDir dir;
  RunResult r = run_rotavg({"average", dataset("case1.csv"), "--expect", "/dev/zero"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "rotavg: /dev/zero:1:1: binary data (NUL byte), not JSON; " + kExpected + "\n");
  EXPECT_TRUE(r.out.empty()) << r.out;  // refused before any work

  const std::string big = sparse_file(dir, "big.json", "{", (std::uintmax_t(64) << 20) + 1);
  r = run_rotavg({"average", dataset("case1.csv"), "--expect", big});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "rotavg: " + big +
                       ": 67108865 bytes: larger than 64 MiB, the most a results file may be; " +
                       kExpected + "\n");

  const std::string huge = dir.write(
      "huge.json", "{\"input\": {\"count\": 50,\n  \"weighted\": false, \"x\": 1e400}}\n");
  r = run_rotavg({"average", dataset("case1.csv"), "--expect", huge});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "rotavg: " + huge + ":2:27: the number 1e400 is beyond the range of a double; " +
                       kExpected + "\n");
}

// A million '[' would take the JSON parser 20 s to refuse: the nesting is
// checked first, and brackets inside strings do not count.
TEST(AuxiliaryInput, AnExpectFileNestedTooDeepIsRefusedAtTheBracket) {
  TempDir dir;
  const std::string deep =
      dir.write("deep.json", "{\"a\": \"[[[[\",\n" + std::string(1000000, '['));
  const RunResult r = run_rotavg({"average", dataset("case1.csv"), "--expect", deep});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "rotavg: " + deep + ":2:64: nested more than 64 deep; " + kExpected + "\n");
}

TEST(AuxiliaryInput, AQuotedLabelOverTwoLinesIsRefusedAtItsOpeningQuote) {
  TempDir dir;
  const std::string csv =
      dir.write("labels.csv", "label,qw,qx,qy,qz\na,1,0,0,0\n\"two\nlines\",1,0,0,0\n");
  const RunResult r = run_rotavg({"average", csv, "--label", "label", "--format", "quat-wxyz"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err, "rotavg: " + csv +
                       ":3:1: unterminated quote in field 1 (label): it does not close on its "
                       "line (line breaks inside quoted fields are not supported)\n");
}

#ifdef ROTAVG_HAVE_RENDER
TEST(AuxiliaryInput, APngToCompareIsBounded) {
  TempDir dir;
  RunResult r = run_rotavg({"compare", "/dev/zero", "/dev/zero"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("not a PNG file: '/dev/zero'"), std::string::npos) << r.err;
  const std::string big =
      sparse_file(dir, "big.png", "\x89PNG\r\n\x1a\n", (std::uintmax_t(256) << 20) + 1);
  r = run_rotavg({"compare", big, big});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("268435457 bytes: larger than 256 MiB, the most a PNG to compare may be: '" +
                       big + "'"),
            std::string::npos)
      << r.err;
}
#endif

}  // namespace
}  // namespace rotavg::cli_test
