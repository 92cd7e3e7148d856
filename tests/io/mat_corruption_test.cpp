// Truncated and corrupted MAT-files: libmatio parses them (no fuzz target of
// ours can), so every prefix of a small file and files with flipped bytes go
// through the reader; each is an InputError (a flipped byte may also leave a
// readable file), never a crash or another exception. Run under ASan in CI.
#include <gtest/gtest.h>
#include <matio.h>

#include <fstream>
#include <iterator>
#include <optional>

#include "io_test_util.hpp"
#include "mat_writer.hpp"
#include "rotavg/core/io/read_rotations.hpp"

namespace {

std::string small_mat(const iotest::TempDir& dir, mat_ft version, matio_compression compression) {
  const std::string path = dir.path("small.mat");
  if (!iotest::write_matrix_mat(path, version,
                                {{"R", {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 0, -1, 0, 0, 0, 0, 1}}},
                                compression))
    return "";
  return iotest::read_file(path);
}

// Reads `bytes` (from memory: the reader hands libmatio a private copy); the
// result, or nullopt for an InputError; anything else fails the test.
std::optional<rotavg::io::ReadResult> reads(const std::string& bytes) {
  try {
    return rotavg::io::parse_rotations(bytes, "corrupt.mat");
  } catch (const rotavg::io::InputError&) {
    return std::nullopt;
  }
}

struct Version {
  const char* name;
  mat_ft ft;
  matio_compression compression;
  std::size_t stride;  // prefix lengths tried: every stride-th (HDF5 files are larger)
};
const Version kVersions[] = {{"v5", MAT_FT_MAT5, MAT_COMPRESSION_NONE, 1},
                             {"v5 zlib", MAT_FT_MAT5, MAT_COMPRESSION_ZLIB, 1},
                             {"v7.3", MAT_FT_MAT73, MAT_COMPRESSION_NONE, 61}};

TEST(MatCorruption, EveryPrefixIsAnInputErrorOrReadsEveryValue) {
  iotest::TempDir dir;
  for (const Version& v : kVersions) {
    SCOPED_TRACE(v.name);
    const std::string whole = small_mat(dir, v.ft, v.compression);
    ASSERT_FALSE(whole.empty());
    const std::optional<rotavg::io::ReadResult> all = reads(whole);
    ASSERT_TRUE(all);
    for (std::size_t n = 0; n < whole.size(); n += v.stride) {
      // Only a cut in the compressed stream's checksum (its last bytes, which
      // libmatio does not check) may still read, and then it reads every value.
      const std::optional<rotavg::io::ReadResult> cut = reads(whole.substr(0, n));
      if (!cut) continue;
      EXPECT_GE(n + 8, whole.size()) << n << " of " << whole.size() << " bytes read";
      ASSERT_EQ(cut->set.size(), all->set.size());
      for (std::size_t i = 0; i < cut->set.size(); ++i)
        EXPECT_EQ(cut->set.rotations[i].coeffs(), all->set.rotations[i].coeffs()) << n;
    }
  }
}

TEST(MatCorruption, FlippedBytesNeverCrash) {
  iotest::TempDir dir;
  for (const Version& v : kVersions) {
    SCOPED_TRACE(v.name);
    const std::string whole = small_mat(dir, v.ft, v.compression);
    ASSERT_FALSE(whole.empty());
    std::size_t refused = 0, tried = 0;
    for (std::size_t at = 0; at < whole.size(); at += v.stride * 3) {
      for (unsigned char mask : {0x01, 0x80, 0xFF}) {
        std::string bad = whole;
        bad[at] = static_cast<char>(bad[at] ^ mask);
        refused += reads(bad).has_value() ? 0 : 1;
        ++tried;
      }
    }
    EXPECT_GT(refused, 0u) << tried;  // the header and the tags matter
  }
}

}  // namespace
