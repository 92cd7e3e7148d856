// Inputs large enough to be parsed in two halves on two threads: same rows,
// same order, exact line numbers in either half.
#include "io_test_util.hpp"

namespace {

using iotest::join;
using iotest::Quat;

constexpr int kRows = 40000;  // about 3.5 MB of text, well above the two-thread threshold

struct Big {
  std::string text;
  std::vector<Quat> rotations;
  std::vector<long> line_of_row;  // 1-based line of each data row
};

// A quat-wxyz table with weights and labels, and blank and comment lines mixed in.
Big make_big() {
  Big b;
  b.rotations = iotest::random_rotations(kRows, 99);
  b.text = "# a large table\nlabel,qw,qx,qy,qz,weight\n";
  long line = 3;
  for (int i = 0; i < kRows; ++i) {
    if (i % 1000 == 7) {
      b.text += "\n# a comment line\n";
      line += 2;
    }
    const Quat& q = b.rotations[static_cast<std::size_t>(i)];
    b.text += "row" + std::to_string(i) + "," + join({q.w(), q.x(), q.y(), q.z()}) + "," +
              std::to_string(i % 7) + "\n";
    b.line_of_row.push_back(line++);
  }
  return b;
}

rotavg::io::ReadOptions weighted() {
  rotavg::io::ReadOptions o;
  o.weights_column = "weight";
  return o;
}

TEST(ReadLarge, RowsKeepTheirOrderAcrossHalves) {
  const Big b = make_big();
  ASSERT_GT(b.text.size(), 3u << 20);
  const auto r = iotest::parse(b.text, weighted());
  ASSERT_EQ(r.set.size(), static_cast<std::size_t>(kRows));
  ASSERT_EQ(r.set.weights.size(), r.set.size());
  ASSERT_EQ(r.set.labels.size(), r.set.size());
  for (int i = 0; i < kRows; ++i) {
    const auto k = static_cast<std::size_t>(i);
    ASSERT_LT(iotest::angle_between(b.rotations[k], r.set.rotations[k]), 1e-12) << i;
    ASSERT_EQ(r.set.weights[k], i % 7) << i;
    ASSERT_EQ(r.set.labels[k], "row" + std::to_string(i));
  }
  EXPECT_TRUE(r.warnings.empty());
}

TEST(ReadLarge, ErrorLineIsExactInTheSecondHalf) {
  Big b = make_big();
  for (int row : {kRows - 3, kRows * 3 / 4, kRows / 2 + 11}) {
    std::string text = b.text;
    const std::string needle = "\nrow" + std::to_string(row) + ",";
    const std::size_t at = text.find(needle);
    ASSERT_NE(at, std::string::npos);
    text.insert(at + needle.size(), "x");  // "row123,x0.5,..."
    const auto e = iotest::error_of(text, weighted());
    EXPECT_EQ(e.line, b.line_of_row[static_cast<std::size_t>(row)]) << e.what();
    EXPECT_EQ(e.column, static_cast<long>(needle.size()));  // just after "rowN,"
    EXPECT_NE(e.message.find("malformed number"), std::string::npos) << e.what();
  }
}

TEST(ReadLarge, TheFirstErrorInFileOrderIsReported) {
  Big b = make_big();
  // A bad row near the end and one near the start: the start one is reported.
  for (int row : {kRows - 5, 20}) {
    const std::string needle = "\nrow" + std::to_string(row) + ",";
    b.text.insert(b.text.find(needle) + needle.size(), "2,");  // an extra field
  }
  const auto e = iotest::error_of(b.text, weighted());
  EXPECT_EQ(e.line, b.line_of_row[20]) << e.what();
  EXPECT_NE(e.message.find("found 7"), std::string::npos) << e.what();
}

TEST(ReadLarge, WarningsOfBothHalvesAreCountedInOrder) {
  std::string text = "qw,qx,qy,qz\n";
  for (int i = 0; i < kRows; ++i) {
    text += i % 2 ? "1.0000003000000000,0.0000000000000000,0,0\n"
                  : "1.0000000000000000,0.0000000000000000,0,0\n";
  }
  const auto r = iotest::parse(text);
  ASSERT_EQ(r.warnings.size(), 6u);
  EXPECT_EQ(r.warnings[0].rfind("t.csv:3:1:", 0), 0u) << r.warnings[0];
  EXPECT_EQ(r.warnings[5],
            "t.csv: ... and " + std::to_string(kRows / 2 - 5) + " more warnings like these");
}

TEST(ReadLarge, SameResultAsReadingInSmallPieces) {
  const Big b = make_big();
  const auto whole = iotest::parse(b.text, weighted());
  // The same rows as many small tables, each far below the two-thread size.
  const std::string header = "label,qw,qx,qy,qz,weight\n";
  std::size_t pos = b.text.find(header) + header.size();
  std::vector<Quat> pieces;
  while (pos < b.text.size()) {
    std::size_t end = b.text.find('\n', std::min(b.text.size() - 1, pos + 100000));
    end = end == std::string::npos ? b.text.size() : end + 1;
    const auto part = iotest::parse(header + b.text.substr(pos, end - pos), weighted());
    pieces.insert(pieces.end(), part.set.rotations.begin(), part.set.rotations.end());
    pos = end;
  }
  ASSERT_EQ(pieces.size(), whole.set.size());
  for (std::size_t i = 0; i < pieces.size(); ++i) {
    ASSERT_EQ(pieces[i].coeffs(), whole.set.rotations[i].coeffs()) << i;
  }
}

}  // namespace

namespace {

// Reads `text` from memory and from a file; both must agree.
rotavg::io::ReadResult read_both(const std::string& text, const rotavg::io::ReadOptions& o) {
  iotest::TempDir dir;
  const std::string path = dir.write("big.csv", text);
  const auto mem = rotavg::io::parse_rotations(text, path, o);
  const auto file = rotavg::io::read_rotations(path, o);
  EXPECT_EQ(file.format, mem.format);
  EXPECT_EQ(file.warnings, mem.warnings);
  EXPECT_EQ(file.set.labels, mem.set.labels);
  EXPECT_EQ(file.set.weights, mem.set.weights);
  EXPECT_EQ(file.set.size(), mem.set.size());
  for (std::size_t i = 0; i < std::min(file.set.size(), mem.set.size()); ++i) {
    if (file.set.rotations[i].coeffs() != mem.set.rotations[i].coeffs()) {
      ADD_FAILURE() << "row " << i << " differs";
      break;
    }
  }
  return file;
}

std::string error_reading_file(const std::string& text) {
  iotest::TempDir dir;
  const std::string path = dir.write("bad.csv", text);
  try {
    rotavg::io::read_rotations(path, weighted());
  } catch (const rotavg::io::InputError& e) {
    return std::string(e.what()).substr(path.size());
  }
  return "no error";
}

TEST(ReadLargeFile, FileAndMemoryAgree) {
  const Big b = make_big();
  const auto r = read_both(b.text, weighted());
  ASSERT_EQ(r.set.size(), static_cast<std::size_t>(kRows));
  EXPECT_LT(iotest::angle_between(b.rotations.back(), r.set.rotations.back()), 1e-12);
  // Without the final newline, the last row still counts.
  EXPECT_EQ(read_both(b.text.substr(0, b.text.size() - 1), weighted()).set.size(),
            static_cast<std::size_t>(kRows));
}

TEST(ReadLargeFile, ErrorsNameTheSameLineAsInMemory) {
  Big b = make_big();
  for (int row : {3, kRows / 3, kRows / 2 + 1, kRows - 1}) {
    std::string text = b.text;
    const std::string needle = "\nrow" + std::to_string(row) + ",";
    text.insert(text.find(needle) + needle.size(), "0.5,");  // too many fields
    const std::string where =
        ":" + std::to_string(b.line_of_row[static_cast<std::size_t>(row)]) + ":";
    EXPECT_EQ(error_reading_file(text).rfind(where, 0), 0u) << error_reading_file(text);
  }
  // A line far beyond the limit in the middle of the file.
  std::string text = b.text;
  const std::string needle = "\nrow" + std::to_string(kRows / 2) + ",";
  text.insert(text.find(needle) + 1, std::string(300000, ' '));
  const std::string err = error_reading_file(text);
  EXPECT_EQ(
      err.rfind(":" + std::to_string(b.line_of_row[kRows / 2]) + ":65537: line longer than", 0), 0u)
      << err;
}

// Rows much shorter than those sampled at the start of a half: the half
// outgrows its estimate and continues in arrays of its own.
TEST(ReadLargeFile, HalvesThatOutgrowTheirEstimate) {
  const int n = 60000;
  const auto qs = iotest::random_rotations(n, 5);
  const std::string head = "label,qw,qx,qy,qz\n";
  auto row = [&](int i, std::size_t label_size) {
    const Quat& q = qs[static_cast<std::size_t>(i)];
    std::string label = std::to_string(i);
    label.resize(std::max(label.size(), label_size), 'x');
    return label + "," + join({q.w(), q.x(), q.y(), q.z()}) + "\n";
  };
  // Long rows first (the first half's sample), then a long block placed so
  // that the middle of the data falls inside it (the second half's sample).
  std::string text = head;
  std::vector<std::size_t> long_rows;
  for (int i = 0; i < n; ++i) {
    const bool first_block = i < 60;
    const bool middle_block = i >= n / 2 && i < n / 2 + 120;
    text += row(i, first_block || middle_block ? 4000 : 0);
  }
  ASSERT_GT(text.size(), 2u << 20);
  const std::size_t mid = head.size() + (text.size() - head.size()) / 2;
  const std::size_t block = text.find("\n" + std::to_string(n / 2) + "x") + 1;
  const std::size_t block_end = text.find("\n" + std::to_string(n / 2 + 120) + ",") + 1;
  ASSERT_LT(block, mid);              // the middle lies in the long block...
  ASSERT_GT(block_end, mid + 70000);  // ...with a whole sample of long rows after it
  const auto r = read_both(text, {});
  ASSERT_EQ(r.set.size(), static_cast<std::size_t>(n));
  ASSERT_EQ(r.set.labels.size(), static_cast<std::size_t>(n));
  for (int i = 0; i < n; i += 997) {
    const auto k = static_cast<std::size_t>(i);
    EXPECT_LT(iotest::angle_between(qs[k], r.set.rotations[k]), 1e-12) << i;
    EXPECT_EQ(r.set.labels[k].substr(0, std::to_string(i).size()), std::to_string(i));
  }
  EXPECT_LT(iotest::angle_between(qs.back(), r.set.rotations.back()), 1e-12);
}

}  // namespace
