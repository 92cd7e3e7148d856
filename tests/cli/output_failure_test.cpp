// A result that cannot be written is not a success: with stdout on a full disk (/dev/full),
// a script must see a non-zero exit code and a message, never exit 0 with the answer lost.
// `generate -o` writes through io::OutputFile: a symbolic link is written through, a FIFO
// or character device in place, a directory or missing directory refused with exit 2, and
// no temporary file is left behind.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "run_rotavg.hpp"

namespace rotavg::cli_test {
namespace {

void expect_write_failure_reported(const std::vector<std::string>& args) {
  const RunResult r = run_rotavg(args, "", "/dev/full");
  EXPECT_EQ(r.signal, 0);
  EXPECT_NE(r.exit_code, 0) << "the output was lost but the exit code says done";
  EXPECT_FALSE(r.err.empty());
}

TEST(CliOutputFailure, AverageTable) {
  expect_write_failure_reported({"average", dataset("case1.csv")});
}

TEST(CliOutputFailure, AverageJson) {
  expect_write_failure_reported({"average", dataset("case1.csv"), "--json"});
}

TEST(CliOutputFailure, GenerateToStdout) { expect_write_failure_reported({"generate", "case1"}); }

namespace fs = std::filesystem;

std::size_t entries(const fs::path& dir) {
  return std::size_t(std::distance(fs::directory_iterator(dir), fs::directory_iterator()));
}

// TMPDIR (where a FIFO's or device's content waits) is the test's directory,
// so that a temporary file left behind is counted.
class GenerateOutput : public ::testing::Test {
 protected:
  void SetUp() override {
    const char* old = std::getenv("TMPDIR");
    had_tmpdir_ = old != nullptr;
    if (old) old_tmpdir_ = old;
    ::setenv("TMPDIR", dir_.path().c_str(), 1);
  }
  void TearDown() override {
    if (had_tmpdir_)
      ::setenv("TMPDIR", old_tmpdir_.c_str(), 1);
    else
      ::unsetenv("TMPDIR");
  }
  std::string at(const std::string& name) const { return (dir_.path() / name).string(); }
  TempDir dir_;
  bool had_tmpdir_ = false;
  std::string old_tmpdir_;
};

TEST_F(GenerateOutput, SymlinkIsWrittenThrough) {
  std::ofstream(at("target.csv")) << "old";
  fs::create_symlink("target.csv", at("link.csv"));
  const RunResult r = run_rotavg({"generate", "case3", "-o", at("link.csv")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_symlink(at("link.csv")));
  EXPECT_EQ(read_file(at("target.csv")).rfind("# rotavg ", 0), 0u);
  EXPECT_EQ(entries(dir_.path()), 2u);
}

TEST_F(GenerateOutput, FifoIsWrittenInPlace) {
  ASSERT_EQ(::mkfifo(at("pipe").c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = read_file(at("pipe")); });
  const RunResult r = run_rotavg({"generate", "case2", "-n", "20000", "-o", at("pipe")});
  if (r.exit_code != 0) std::ofstream(at("pipe")) << "";  // release the reader
  reader.join();
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(received.rfind("# rotavg ", 0), 0u);
  EXPECT_GT(received.size(), 20000u * 40);  // all rows, more than a pipe buffer
  EXPECT_TRUE(fs::is_fifo(at("pipe")));
  EXPECT_EQ(entries(dir_.path()), 1u);
}

TEST_F(GenerateOutput, CharacterDevicesAreWrittenInPlace) {
  const RunResult r = run_rotavg({"generate", "case1", "-o", "/dev/null"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::is_character_file("/dev/null"));
  const RunResult full = run_rotavg({"generate", "case1", "-o", "/dev/full"});
  EXPECT_EQ(full.exit_code, 2);
  EXPECT_NE(full.err.find("/dev/full: write failed: No space left on device"), std::string::npos)
      << full.err;
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
  EXPECT_EQ(entries(dir_.path()), 0u);
}

TEST_F(GenerateOutput, WhatCannotBeWrittenIsRefusedWithExit2) {
  fs::create_directory(at("sub"));
  const auto expect_refused = [&](const std::string& path, const std::string& what) {
    const RunResult r = run_rotavg({"generate", "case1", "-o", path});
    EXPECT_EQ(r.exit_code, 2) << path << "\n" << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << path << "\n" << r.err;
  };
  expect_refused(at("sub"), "-o " + at("sub") + ": is a directory");
  expect_refused(at("sub") + "/", "not a file name (ends with '/')");
  expect_refused(at("missing/out.csv"), "directory " + at("missing") + " does not exist");
  fs::create_symlink("sub", at("dir-link"));
  expect_refused(at("dir-link"), "is a symbolic link to a directory");
  EXPECT_EQ(entries(dir_.path()), 2u);
  EXPECT_EQ(entries(at("sub")), 0u);
}

}  // namespace
}  // namespace rotavg::cli_test
