// The CSV writer: every format reads back (through the library's reader) as the
// same rotations, weights and labels; 17 significant digits; no partial files.
#include "rotavg/core/io/write_rotations.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "rotavg/core/euler.hpp"
#include "rotavg/core/generators.hpp"
#include "rotavg/core/io/read_rotations.hpp"
#include "test_support/read_file.hpp"
#include "test_support/temp_dir.hpp"

namespace rotavg {
namespace {

namespace fs = std::filesystem;

double quat_distance(const Quat& a, const Quat& b) {
  return std::min((a.coeffs() - b.coeffs()).norm(), (a.coeffs() + b.coeffs()).norm());
}

RotationSet sample_set(bool weights, bool labels) {
  RotationSet set = generate_case2(60, 1.0, Vec3(0.3, 0.2, 0.1), 9);
  // Angles 0 and pi, where the representations are hardest.
  set.rotations.push_back(Quat::Identity());
  set.rotations.push_back(Quat(0, 0, 0.6, 0.8));
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (weights) set.weights.push_back(0.25 * static_cast<double>(i % 7));
    if (labels)
      set.labels.push_back(i % 3 == 0 ? "s, \"" + std::to_string(i) + "\" #x"
                                      : "t" + std::to_string(i));
  }
  return set;
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

TEST(WriteRotations, EveryFormatReadsBack) {
  const RotationSet set = sample_set(true, true);
  for (const std::string& format : io::writable_formats()) {
    std::ostringstream out;
    io::write_rotations_csv(out, set, format, "test set");
    io::ReadOptions options;
    options.weights_column = "weight";
    // Euler headers (a1,a2,a3) do not name their sequence: the reader needs it.
    if (format.rfind("euler-", 0) == 0) options.format = format;
    const io::ReadResult back = io::parse_rotations(out.str(), format, options);
    EXPECT_EQ(back.format, format);
    ASSERT_EQ(back.set.size(), set.size()) << format;
    for (std::size_t i = 0; i < set.size(); ++i)
      EXPECT_LE(quat_distance(back.set.rotations[i], set.rotations[i]), 1e-14) << format << i;
    EXPECT_EQ(back.set.weights, set.weights) << format;
    EXPECT_EQ(back.set.labels, set.labels) << format;
  }
}

TEST(WriteRotations, CommentHeaderAndColumns) {
  const RotationSet plain = sample_set(false, false);
  std::ostringstream out;
  io::write_rotations_csv(out, plain, "matrix", "case2 N=60\nsecond line");
  const auto lines = lines_of(out.str());
  ASSERT_EQ(lines.size(), plain.size() + 3);
  EXPECT_EQ(lines[0], std::string("# rotavg ") + ROTAVG_VERSION + " case2 N=60");
  EXPECT_EQ(lines[1], "# second line");
  EXPECT_EQ(lines[2], "r11,r12,r13,r21,r22,r23,r31,r32,r33");

  const std::pair<const char*, const char*> headers[] = {
      {"quat-wxyz", "qw,qx,qy,qz,weight,label"}, {"quat-xyzw", "qx,qy,qz,qw,weight,label"},
      {"rotvec", "rx,ry,rz,weight,label"},       {"axis-angle", "ax,ay,az,angle,weight,label"},
      {"euler-ZYX", "a1,a2,a3,weight,label"},
  };
  const RotationSet full = sample_set(true, true);
  for (const auto& [format, header] : headers) {
    std::ostringstream o;
    io::write_rotations_csv(o, full, format, "");
    const auto l = lines_of(o.str());
    EXPECT_EQ(l[0], std::string("# rotavg ") + ROTAVG_VERSION);
    EXPECT_EQ(l[1], header);
  }
}

TEST(WriteRotations, SeventeenDigitsAreExact) {
  const RotationSet set = sample_set(false, false);
  std::ostringstream out;
  io::write_rotations_csv(out, set, "quat-wxyz", "");
  const auto lines = lines_of(out.str());
  for (std::size_t i = 0; i < set.size(); ++i) {
    const std::string& row = lines[i + 2];
    const char* p = row.c_str();
    const Quat& q = set.rotations[i];
    const double want[4] = {q.w(), q.x(), q.y(), q.z()};
    for (int k = 0; k < 4; ++k) {
      char* end = nullptr;
      EXPECT_EQ(std::strtod(p, &end), want[k]) << row;  // bit for bit
      p = *end == ',' ? end + 1 : end;
    }
    EXPECT_EQ(*p, '\0');
  }
}

TEST(WriteRotations, RejectsBadArguments) {
  RotationSet set = sample_set(false, false);
  std::ostringstream out;
  EXPECT_THROW(io::write_rotations_csv(out, set, "quaternion", ""), std::invalid_argument);
  EXPECT_THROW(io::write_rotations_csv(out, set, "euler-XYx", ""), std::invalid_argument);
  EXPECT_THROW(io::write_rotations_csv(out, set, "euler-xxz", ""), std::invalid_argument);
  set.labels = {"only one"};
  EXPECT_THROW(io::write_rotations_csv(out, set, "rotvec", ""), std::invalid_argument);
  EXPECT_FALSE(io::is_writable_format("auto"));
  EXPECT_TRUE(io::is_writable_format("euler-zxz"));
  EXPECT_EQ(io::writable_formats().size(), 5u + 24u);
}

class WriteFile : public ::testing::Test {
 protected:
  std::size_t entries() const {
    return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir_), {}));
  }
  test_support::TempDir tmp_{"write"};
  const fs::path dir_ = tmp_.path();
};

std::string slurp(const fs::path& p) { return test_support::read_file(p); }

TEST_F(WriteFile, WritesTheSameTextAndReplaces) {
  const RotationSet set = sample_set(true, true);
  const fs::path path = dir_ / "out.csv";
  { std::ofstream(path) << "old content\n"; }
  io::write_rotations_file(path.string(), set, "rotvec", "c");
  std::ostringstream want;
  io::write_rotations_csv(want, set, "rotvec", "c");
  EXPECT_EQ(slurp(path), want.str());
  EXPECT_EQ(entries(), 1u);  // no temporary left behind
}

TEST_F(WriteFile, UnwritablePathLeavesNothing) {
  const RotationSet set = sample_set(false, false);
  const fs::path missing = dir_ / "no-such-dir" / "out.csv";
  try {
    io::write_rotations_file(missing.string(), set, "quat-wxyz", "");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(entries(), 0u);
  // A bad format fails before anything is created.
  EXPECT_THROW(io::write_rotations_file((dir_ / "x.csv").string(), set, "nope", ""),
               std::invalid_argument);
  EXPECT_EQ(entries(), 0u);
}

TEST_F(WriteFile, FailedRenameRemovesTheTemporary) {
  // The target is a non-empty directory: writing works, the final rename fails.
  const RotationSet set = sample_set(false, false);
  fs::create_directory(dir_ / "taken");
  fs::create_directory(dir_ / "taken" / "inner");
  EXPECT_THROW(io::write_rotations_file((dir_ / "taken").string(), set, "rotvec", ""),
               std::runtime_error);
  EXPECT_EQ(entries(), 1u);
  EXPECT_TRUE(fs::is_directory(dir_ / "taken"));
}

}  // namespace
}  // namespace rotavg
