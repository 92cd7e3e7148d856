// The chunked loader must give exactly what the one-piece reader gives,
// including the file's own line and column in errors.
#include "rotavg/widgets/loader.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "gui_test_util.hpp"
#include "rotavg/core/generators.hpp"
#include "rotavg/core/io/write_rotations.hpp"

using namespace rotavg;

namespace {
std::string write_text(const std::string& name, const std::string& text) {
  const std::string path = test::temp_path(QString::fromStdString(name)).toStdString();
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string case2_csv(int n, const std::string& format) {
  std::ostringstream out;
  io::write_rotations_csv(out, generate_case2(n, 0.3, case2_default_mean(), 11), format, "test");
  return out.str();
}
}  // namespace

TEST(Loader, ChunkedEqualsOnePieceReader) {
  for (const std::string format : {"quat-wxyz", "matrix", "rotvec"}) {
    const std::string path = write_text("chunked-" + format + ".csv", case2_csv(1500, format));
    const io::ReadResult whole = io::read_rotations(path);
    std::vector<double> seen;
    const io::ReadResult chunked = widgets::load_rotations(
        path, {}, [&](double f) { return seen.push_back(f), true; }, 2048);
    ASSERT_EQ(chunked.set.size(), whole.set.size()) << format;
    EXPECT_EQ(chunked.format, whole.format);
    for (std::size_t i = 0; i < whole.set.size(); ++i) {
      ASSERT_EQ(chunked.set.rotations[i].coeffs(), whole.set.rotations[i].coeffs()) << i;
    }
    ASSERT_GT(seen.size(), 10u);  // many chunks, each reported
    for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i], seen[i - 1]);
    EXPECT_EQ(seen.back(), 1.0);
  }
}

TEST(Loader, ChunkedErrorNamesTheFileLineAndColumn) {
  std::string text = case2_csv(1200, "quat-wxyz");
  // Break one value far into the file, in a later chunk.
  std::size_t pos = 0;
  for (int line = 1; line < 900; ++line) pos = text.find('\n', pos) + 1;
  const std::size_t comma = text.find(',', pos);
  text.replace(comma + 1, 3, "x.y");
  const std::string path = write_text("broken.csv", text);
  long line = 0, column = 0;
  try {
    io::read_rotations(path);
    FAIL() << "the reader accepted a malformed number";
  } catch (const io::InputError& e) {
    line = e.line;
    column = e.column;
  }
  ASSERT_EQ(line, 900);
  try {
    widgets::load_rotations(path, {}, {}, 2048);
    FAIL() << "the chunked loader accepted a malformed number";
  } catch (const io::InputError& e) {
    EXPECT_EQ(e.line, line);
    EXPECT_EQ(e.column, column);
    EXPECT_EQ(e.file, path);
  }
}

TEST(Loader, CancelStopsTheLoad) {
  const std::string path = write_text("cancel.csv", case2_csv(3000, "quat-wxyz"));
  int calls = 0;
  EXPECT_THROW(widgets::load_rotations(
                   path, {}, [&](double) { return ++calls < 3; }, 1024),
               widgets::Cancelled);
  EXPECT_EQ(calls, 3);
}
