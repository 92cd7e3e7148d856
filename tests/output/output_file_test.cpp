// io::OutputFile: a regular file is replaced atomically, a symbolic link is
// written through, a FIFO or character device is written in place, and
// everything else is refused before anything is written; no temporary file
// survives an error.
#include "rotavg/core/io/output_file.hpp"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "rotavg/core/io/protected_inputs.hpp"
#include "test_support/read_file.hpp"
#include "test_support/temp_dir.hpp"

namespace rotavg::io {
namespace {

namespace fs = std::filesystem;

using test_support::read_file;

std::vector<std::string> names_in(const std::string& dir) {
  std::vector<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

class OutputFileTest : public ::testing::Test {
 protected:
  std::string at(const std::string& name) const { return dir_ + "/" + name; }
  // The message of the OutputError that writing `path` throws.
  static std::string refusal(const std::string& path) { return refusal_with(path, "data"); }
  static std::string refusal_with(const std::string& path, const std::string& content) {
    try {
      write_output_file(path, content);
    } catch (const OutputError& e) {
      return e.what();
    }
    return "(no error)";
  }
  test_support::TempDir tmp_{"output-test"};
  const std::string dir_ = tmp_.path().string();
};

// A file the process reads as data is no output, however it is reached (by
// name, a link, a hard link); forgetting the inputs frees it again.
TEST_F(OutputFileTest, AProtectedInputIsNeverReplaced) {
  write_output_file(at("data.csv"), "1,0,0,0\n");
  fs::create_symlink(at("data.csv"), at("link.csv"));
  fs::create_hard_link(at("data.csv"), at("hard.csv"));
  protect_input(at("link.csv"), "the input file");
  protect_input(at("missing.csv"), "the input file");  // nothing there to lose: ignored
  protect_input("/dev/null", "the input file");        // not a regular file: ignored
  for (const std::string name : {"data.csv", "link.csv", "hard.csv"}) {
    EXPECT_EQ(refusal(at(name)), at(name) + ": is the input file " + at("link.csv") +
                                     " (the output would replace it)");
    EXPECT_THROW(check_output_path(at(name)), OutputError);
  }
  EXPECT_EQ(read_file(at("data.csv")), "1,0,0,0\n");
  write_output_file(at("missing.csv"), "new\n");  // created after it was named: not read
  write_output_file("/dev/null", "x");
  clear_protected_inputs();
  write_output_file(at("data.csv"), "replaced\n");
  EXPECT_EQ(read_file(at("hard.csv")), "1,0,0,0\n");  // a rename replaces the name only
  EXPECT_EQ(read_file(at("data.csv")), "replaced\n");
}

TEST_F(OutputFileTest, NewFileIsWrittenAndNoTemporaryRemains) {
  write_output_file(at("out.txt"), "hello\n");
  EXPECT_EQ(read_file(at("out.txt")), "hello\n");
  EXPECT_EQ(names_in(dir_), std::vector<std::string>{"out.txt"});
  EXPECT_EQ(check_output_path(at("out.txt")), OutputKind::file);
}

TEST_F(OutputFileTest, ExistingFileIsReplacedAndKeepsItsPermissions) {
  std::ofstream(at("out.txt")) << "old content that is longer";
  ::chmod(at("out.txt").c_str(), 0640);
  write_output_file(at("out.txt"), "new");
  EXPECT_EQ(read_file(at("out.txt")), "new");
  struct stat st {};
  ASSERT_EQ(::stat(at("out.txt").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 07777, 0640u);
  EXPECT_EQ(names_in(dir_), std::vector<std::string>{"out.txt"});
}

TEST_F(OutputFileTest, ExistingFileKeepsItsOwnerWhereAllowed) {
  if (::geteuid() != 0) GTEST_SKIP() << "only root may give a file away";
  std::ofstream(at("theirs.txt")) << "old";
  ASSERT_EQ(::chown(at("theirs.txt").c_str(), 65534, 65534), 0);
  write_output_file(at("theirs.txt"), "new");
  struct stat st {};
  ASSERT_EQ(::stat(at("theirs.txt").c_str(), &st), 0);
  EXPECT_EQ(st.st_uid, 65534u);
  EXPECT_EQ(st.st_gid, 65534u);
  EXPECT_EQ(read_file(at("theirs.txt")), "new");
}

TEST_F(OutputFileTest, TemporaryFileIsNextToTheTargetWithTheSuffix) {
  OutputFile out(at("fig.svg"), ".svg");
  EXPECT_EQ(out.kind(), OutputKind::file);
  EXPECT_EQ(fs::path(out.temp_path()).parent_path(), fs::path(dir_));
  EXPECT_EQ(fs::path(out.temp_path()).extension(), ".svg");
  EXPECT_TRUE(fs::exists(out.temp_path()));
  EXPECT_FALSE(fs::exists(at("fig.svg")));  // nothing at the destination before commit()
}

TEST_F(OutputFileTest, UncommittedOutputLeavesNothingAndKeepsTheOldFile) {
  std::ofstream(at("keep.txt")) << "precious";
  {
    OutputFile out(at("keep.txt"));
    std::ofstream(out.temp_path()) << "half";
  }  // e.g. the renderer threw
  EXPECT_EQ(read_file(at("keep.txt")), "precious");
  { OutputFile out(at("new.txt")); }
  EXPECT_EQ(names_in(dir_), std::vector<std::string>{"keep.txt"});
}

TEST_F(OutputFileTest, SymlinkIsWrittenThroughAndStaysALink) {
  std::ofstream(at("target.txt")) << "old";
  fs::create_symlink("target.txt", at("relative-link"));
  fs::create_symlink(at("target.txt"), at("absolute-link"));
  write_output_file(at("relative-link"), "via relative");
  EXPECT_TRUE(fs::is_symlink(at("relative-link")));
  EXPECT_EQ(read_file(at("target.txt")), "via relative");
  write_output_file(at("absolute-link"), "via absolute");
  EXPECT_TRUE(fs::is_symlink(at("absolute-link")));
  EXPECT_EQ(fs::read_symlink(at("absolute-link")), fs::path(at("target.txt")));
  EXPECT_EQ(read_file(at("target.txt")), "via absolute");
  EXPECT_EQ(names_in(dir_),
            (std::vector<std::string>{"absolute-link", "relative-link", "target.txt"}));
}

TEST_F(OutputFileTest, SymlinkIntoAnotherDirectoryAndChainsOfLinks) {
  fs::create_directories(at("sub"));
  std::ofstream(at("sub/target.txt")) << "old";
  fs::create_symlink("sub/target.txt", at("one"));
  fs::create_symlink("one", at("two"));
  write_output_file(at("two"), "through two links");
  EXPECT_TRUE(fs::is_symlink(at("one")));
  EXPECT_TRUE(fs::is_symlink(at("two")));
  EXPECT_EQ(read_file(at("sub/target.txt")), "through two links");
  EXPECT_EQ(names_in(at("sub")), std::vector<std::string>{"target.txt"});
}

TEST_F(OutputFileTest, DanglingSymlinkCreatesItsTarget) {
  fs::create_directories(at("sub"));
  fs::create_symlink("sub/new.txt", at("link"));
  write_output_file(at("link"), "created");
  EXPECT_TRUE(fs::is_symlink(at("link")));
  EXPECT_EQ(read_file(at("sub/new.txt")), "created");
  fs::create_symlink("missing-dir/new.txt", at("bad-link"));
  EXPECT_NE(refusal(at("bad-link")).find("does not exist"), std::string::npos)
      << refusal(at("bad-link"));
}

TEST_F(OutputFileTest, SymlinkLoopAndLinkToDirectoryAreRefused) {
  fs::create_symlink("loop-b", at("loop-a"));
  fs::create_symlink("loop-a", at("loop-b"));
  EXPECT_NE(refusal(at("loop-a")).find("too many levels of symbolic links"), std::string::npos)
      << refusal(at("loop-a"));
  fs::create_directories(at("sub"));
  fs::create_symlink("sub", at("dir-link"));
  EXPECT_NE(refusal(at("dir-link")).find("is a symbolic link to a directory"), std::string::npos)
      << refusal(at("dir-link"));
  EXPECT_TRUE(fs::is_directory(at("sub")));
}

TEST_F(OutputFileTest, FifoIsWrittenInPlace) {
  ASSERT_EQ(::mkfifo(at("pipe").c_str(), 0600), 0);
  EXPECT_EQ(check_output_path(at("pipe")), OutputKind::stream);
  std::string received;
  std::thread reader([&] { received = read_file(at("pipe")); });
  const std::string big(1 << 20, 'x');  // more than a pipe buffer
  write_output_file(at("pipe"), big);
  reader.join();
  EXPECT_EQ(received, big);
  struct stat st {};
  ASSERT_EQ(::lstat(at("pipe").c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  EXPECT_EQ(names_in(dir_), std::vector<std::string>{"pipe"});
}

TEST_F(OutputFileTest, FifoThroughASymlink) {
  ASSERT_EQ(::mkfifo(at("pipe").c_str(), 0600), 0);
  fs::create_symlink("pipe", at("link"));
  std::string received;
  std::thread reader([&] { received = read_file(at("pipe")); });
  write_output_file(at("link"), "through the link");
  reader.join();
  EXPECT_EQ(received, "through the link");
  EXPECT_TRUE(fs::is_symlink(at("link")));
  EXPECT_TRUE(fs::is_fifo(at("pipe")));
}

TEST_F(OutputFileTest, FifoReaderThatLeavesEarlyIsAnErrorNotADeath) {
  ASSERT_EQ(::mkfifo(at("pipe").c_str(), 0600), 0);
  std::thread reader([&] {
    const int fd = ::open(at("pipe").c_str(), O_RDONLY);
    char c;
    if (fd >= 0) {
      (void)::read(fd, &c, 1);
      ::close(fd);
    }
  });
  const std::string big(8 << 20, 'x');
  const std::string message = refusal_with(at("pipe"), big);
  reader.join();
  EXPECT_NE(message.find("the reader closed the pipe"), std::string::npos) << message;
}

TEST_F(OutputFileTest, DevNullIsWrittenAndStaysACharacterDevice) {
  // The stream's content waits in TMPDIR: it must be gone afterwards.
  const std::string tmp = at("tmp");
  fs::create_directories(tmp);
  const char* old = std::getenv("TMPDIR");
  const std::string saved = old ? old : "";
  ::setenv("TMPDIR", tmp.c_str(), 1);
  EXPECT_EQ(check_output_path("/dev/null"), OutputKind::stream);
  write_output_file("/dev/null", "discarded");
  {
    OutputFile out("/dev/null", ".svg");
    EXPECT_EQ(fs::path(out.temp_path()).parent_path(), fs::path(tmp));
  }
  if (old)
    ::setenv("TMPDIR", saved.c_str(), 1);
  else
    ::unsetenv("TMPDIR");
  struct stat st {};
  ASSERT_EQ(::lstat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_TRUE(names_in(tmp).empty());
}

TEST_F(OutputFileTest, FullDeviceReportsTheFailure) {
  const std::string message = refusal("/dev/full");
  EXPECT_NE(message.find("/dev/full: write failed: No space left on device"), std::string::npos)
      << message;
  struct stat st {};
  ASSERT_EQ(::lstat("/dev/full", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

TEST_F(OutputFileTest, WhatCannotBeWrittenIsRefusedBeforeWriting) {
  fs::create_directories(at("sub"));
  EXPECT_EQ(refusal(at("sub")), at("sub") + ": is a directory");
  EXPECT_EQ(refusal(at("sub") + "/"), at("sub") + "/: not a file name (ends with '/')");
  EXPECT_EQ(refusal(""), "'': not a file name (empty)");
  EXPECT_EQ(refusal(at("missing/out.txt")),
            at("missing/out.txt") + ": directory " + at("missing") + " does not exist");
  std::ofstream(at("file.txt")) << "x";
  EXPECT_EQ(refusal(at("file.txt/out.txt")),
            at("file.txt/out.txt") + ": " + at("file.txt") + " is not a directory");
  EXPECT_NE(refusal(std::string(5000, 'a')).find("File name too long"), std::string::npos);
  // A block device, if the machine shows one.
  for (const char* dev : {"/dev/loop0", "/dev/sda", "/dev/vda", "/dev/nvme0n1"}) {
    struct stat st {};
    if (::stat(dev, &st) == 0 && S_ISBLK(st.st_mode)) {
      EXPECT_NE(refusal(dev).find("is a block device"), std::string::npos) << refusal(dev);
      break;
    }
  }
  EXPECT_EQ(names_in(dir_), (std::vector<std::string>{"file.txt", "sub"}));
  EXPECT_TRUE(names_in(at("sub")).empty());
}

TEST_F(OutputFileTest, SocketIsRefused) {
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  const std::string path = at("sock");
  if (path.size() >= sizeof addr.sun_path) GTEST_SKIP() << "temp path too long for a socket";
  std::copy(path.begin(), path.end(), addr.sun_path);
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  EXPECT_NE(refusal(path).find("is a socket"), std::string::npos) << refusal(path);
  ::close(fd);
}

TEST_F(OutputFileTest, UnwritableDirectoryAndFileAreRefused) {
  if (::geteuid() == 0) GTEST_SKIP() << "root may write anywhere";
  fs::create_directories(at("ro"));
  std::ofstream(at("ro/old.txt")) << "x";
  ::chmod(at("ro").c_str(), 0500);
  EXPECT_NE(refusal(at("ro/new.txt")).find("is not writable"), std::string::npos);
  EXPECT_NE(refusal(at("ro/old.txt")).find("is not writable"), std::string::npos);
  ::chmod(at("ro").c_str(), 0700);
  std::ofstream(at("locked.txt")) << "x";
  ::chmod(at("locked.txt").c_str(), 0400);
  EXPECT_NE(refusal(at("locked.txt")).find("is not writable"), std::string::npos);
  EXPECT_EQ(read_file(at("locked.txt")), "x");
}

TEST_F(OutputFileTest, CheckingCreatesNothing) {
  EXPECT_EQ(check_output_path(at("new.txt")), OutputKind::file);
  EXPECT_THROW(check_output_path(at("missing/new.txt")), OutputError);
  EXPECT_TRUE(names_in(dir_).empty());
}

}  // namespace
}  // namespace rotavg::io
