// NUL bytes and invalid UTF-8 are errors at their line and column anywhere in
// the file (also beyond the first 64 KiB, also in comments), from memory, a
// file read in blocks on two threads, and a pipe; valid UTF-8 is accepted
// wherever block and read boundaries fall.
#include <memory>

#include "io_test_util.hpp"
#include "pipe_util.hpp"

namespace {

using namespace std::string_literals;
using rotavg::io::InputError;

const std::string kRow = "0.1,0.2,0.3\n";  // 12 bytes

// A header, then `rows` valid rotvec rows, then `tail`.
std::string rows_then(int rows, const std::string& tail) {
  std::string s = "rx,ry,rz\n";
  for (int i = 0; i < rows; ++i) s += kRow;
  return s + tail;
}

// The error of `text` read from memory, a file and a pipe: all must be the
// binary error at `line`:`column`.
void expect_binary_at(const std::string& text, long line, long column) {
  iotest::TempDir dir;
  const std::string path = dir.write("t.csv", text);
  for (const char* source : {"memory", "file", "pipe"}) {
    SCOPED_TRACE(source);
    std::unique_ptr<iotest::Pipe> pipe;
    try {
      if (source == std::string("memory")) {
        rotavg::io::parse_rotations(text, "t.csv");
      } else if (source == std::string("file")) {
        rotavg::io::read_rotations(path);
      } else {
        pipe = std::make_unique<iotest::Pipe>(text, 1000);
        rotavg::io::read_rotations(pipe->path());
      }
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.line, line) << e.what();
      EXPECT_EQ(e.column, column) << e.what();
      EXPECT_NE(e.message.find("binary data"), std::string::npos) << e.what();
    }
  }
}

// Rows read from memory, a file and a pipe (all the same).
std::size_t rows_everywhere(const std::string& text) {
  iotest::TempDir dir;
  const std::string path = dir.write("t.csv", text);
  const std::size_t n = rotavg::io::parse_rotations(text, "t.csv").set.size();
  EXPECT_EQ(rotavg::io::read_rotations(path).set.size(), n);
  for (std::size_t piece : {1u, 777u, 65536u}) {
    if (piece == 1 && text.size() > 100000) continue;
    iotest::Pipe pipe(text, piece);
    EXPECT_EQ(rotavg::io::read_rotations(pipe.path()).set.size(), n) << piece;
  }
  return n;
}

TEST(ReadBinary, NulOrInvalidUtf8BeyondTheFirst64KiB) {
  expect_binary_at(rows_then(10000, "0.1,\0,0.3\n"s), 10002, 5);
  expect_binary_at(rows_then(10000, "0.1,0.2,0.3\xff\n"), 10002, 12);
  expect_binary_at(rows_then(10000, "0.1,0.2,0.3 # \xc3\n"), 10002, 15);  // cut short
  expect_binary_at(rows_then(10000, "0.1,0.2,0.3\n\xc3"), 10003, 1);      // cut by the end
}

TEST(ReadBinary, InComments) {
  expect_binary_at(rows_then(3, "# a\0b\n"s + kRow), 5, 4);
  expect_binary_at(rows_then(30000, "# caf\xe9\n" + kRow), 30002, 6);
  expect_binary_at(rows_then(30000, "0.1,0.2,0.3 # \xed\xa0\x80 surrogate\n"), 30002, 15);
  expect_binary_at(rows_then(30000, "# \xc0\xaf overlong\n"), 30002, 3);
  expect_binary_at(rows_then(30000, "# \xf4\x90\x80\x80 beyond U+10FFFF\n"), 30002, 3);
  // Comments before the header, more than 64 KiB of them.
  std::string head;
  for (int i = 0; i < 8000; ++i) head += "# padding\n";
  expect_binary_at(head + "# \0\n"s + "rx,ry,rz\n" + kRow, 8001, 3);
  // ... or a first data row there: binary, not a malformed number.
  expect_binary_at(head + "0.1,0.2,\0\n"s + kRow, 8001, 9);
}

// Large enough for two threads and many 256 KiB blocks.
TEST(ReadBinary, InTheSecondHalfOfALargeFile) {
  expect_binary_at(rows_then(200000, "0.1,0.2,\0\n"s + kRow), 200002, 9);
  std::string text = rows_then(200000, "");
  const std::size_t at = 9 + 12 * 150000 + 4;  // line 150002, column 5
  text[at] = '\x80';
  expect_binary_at(text, 150002, 5);
}

TEST(ReadBinary, ValidUtf8AcrossEveryBoundary) {
  // Labels and comments with 2-, 3- and 4-byte characters placed across the
  // 64 KiB check, the 64 KiB pipe reads and the 256 KiB file blocks.
  for (std::size_t boundary : {std::size_t(65536), std::size_t(262144), std::size_t(1) << 20}) {
    for (const std::string ch : {"\xc3\xa9", "\xe2\x82\xac", "\xf0\x9f\x98\x80"}) {
      for (std::size_t shift = 1; shift < ch.size(); ++shift) {
        SCOPED_TRACE(std::to_string(boundary) + "/" + std::to_string(shift));
        std::string text = "label,rx,ry,rz\n";
        while (text.size() + 40 < boundary) text += "a,0.1,0.2,0.3 # padding\n";
        const std::size_t gap = boundary - shift - text.size() - 1;  // '#', blanks, character
        text += "#" + std::string(gap, ' ');
        text += ch + "\n";
        text += ch + ",0.1,0.2,0.3\n";
        for (int i = 0; i < 100; ++i) text += "b,0.1,0.2,0.3\n";
        ASSERT_EQ(text.substr(boundary - shift, ch.size()), ch);
        const std::size_t rows = rows_everywhere(text);
        EXPECT_GT(rows, 100u);
      }
    }
  }
}

TEST(ReadBinary, Utf16IsNamed) {
  iotest::TempDir dir;
  const std::string text = "\xff\xfeq\0w\0,\0"s;
  for (const std::string& path : {dir.write("u.csv", text), std::string()}) {
    std::unique_ptr<iotest::Pipe> pipe;
    if (path.empty()) pipe = std::make_unique<iotest::Pipe>(text, 1);
    try {
      rotavg::io::read_rotations(path.empty() ? pipe->path() : path);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      EXPECT_NE(e.message.find("UTF-16"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
