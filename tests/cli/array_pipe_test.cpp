// Binary files through pipes: .npy, .npz, MAT-files (v5 and v7.3) and C3D
// read from standard input (a pipe), from /dev/stdin and from a FIFO named on
// the command line give what the same file gives; a truncated stream is an
// error with exit code 2.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <matio.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <thread>

#include "mat_writer.hpp"
#include "npy_writer.hpp"
#include "run_rotavg.hpp"

namespace rotavg::cli_test {
namespace {

const std::vector<double> kTwoMatrices{1, 0, 0, 0, 1, 0, 0, 0, 1, 0, -1, 0, 1, 0, 0, 0, 0, 1};

// A FIFO in `dir` fed `bytes` by a thread once a reader opens it.
class Fifo {
 public:
  Fifo(const TempDir& dir, std::string bytes) : path_((dir.path() / "fifo").string()) {
    ::signal(SIGPIPE, SIG_IGN);
    made_ = ::mkfifo(path_.c_str(), 0600) == 0;
    writer_ = std::thread([this, bytes = std::move(bytes)] {
      // Non-blocking open until the reader is there, so a reader that never comes is no hang.
      int fd = -1;
      for (int i = 0; i < 60000 && fd < 0 && !stop_; ++i) {
        fd = ::open(path_.c_str(), O_WRONLY | O_NONBLOCK | O_CLOEXEC);
        if (fd < 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
      if (fd < 0) return;
      ::fcntl(fd, F_SETFL, 0);
      for (std::size_t off = 0; off < bytes.size();) {  // in pieces, as a producer writes
        const ssize_t n =
            ::write(fd, bytes.data() + off, std::min<std::size_t>(1000, bytes.size() - off));
        if (n <= 0) break;
        off += static_cast<std::size_t>(n);
      }
      ::close(fd);
    });
  }
  ~Fifo() {
    stop_ = true;
    writer_.join();
  }
  Fifo(const Fifo&) = delete;
  Fifo& operator=(const Fifo&) = delete;
  const std::string& path() const { return path_; }
  bool made() const { return made_; }

 private:
  std::string path_;
  bool made_ = false;
  std::atomic<bool> stop_{false};
  std::thread writer_;
};

std::string mat_bytes(const TempDir& dir, mat_ft version) {
  const std::string path = (dir.path() / "r.mat").string();
  // The identity and a quarter turn about z, 3x3x2 in MATLAB's order.
  if (!iotest::write_matrix_mat(path, version,
                                {{"R", {1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 0, -1, 0, 0, 0, 0, 1}}}))
    return "";
  return read_file(path);
}

// The report without its first line (which names the file) and the methods'
// times (the last field of their rows).
std::string body(const std::string& out) {
  std::string kept;
  std::size_t pos = std::min(out.size(), out.find('\n'));
  while (pos < out.size()) {
    std::size_t end = out.find('\n', pos + 1);
    if (end == std::string::npos) end = out.size();
    std::string line = out.substr(pos, end - pos);
    // A result row, "ok" or "ok*" (with a caveat, e.g. an undefined axis): its time varies.
    if (line.find(" ok ") != std::string::npos || line.find(" ok* ") != std::string::npos) {
      line = line.substr(0, line.find_last_of(' '));
      line = line.substr(0, line.find_last_not_of(' ') + 1);  // the times' column width varies
    }
    kept += line;
    pos = end;
  }
  return kept;
}

struct Kind {
  const char* name;
  std::string bytes;
  const char* format;  // as the first line of the report says it
};

std::vector<Kind> kinds(const TempDir& dir) {
  return {
      {"npy", iotest::npy_bytes({2, 3, 3}, kTwoMatrices), "format npy matrix"},
      {"npz",
       iotest::zip_bytes({{"R.npy", iotest::npy_bytes({2, 3, 3}, kTwoMatrices)},
                          {"weights.npy", iotest::npy_bytes({2}, {1.0, 3.0})}},
                         true),
       "format npz matrix (entry R), weighted by entry 'weights'"},
      {"mat5", mat_bytes(dir, MAT_FT_MAT5), "format mat v5 matrix (variable R)"},
      {"mat73", mat_bytes(dir, MAT_FT_MAT73), "format mat v7.3 matrix (variable R)"},
      {"c3d", read_file(dataset("pendulum-markers.c3d")), "format markers-c3d"},
  };
}

TEST(CliArrayPipes, EveryBinaryKindThroughAPipeAFifoAndDevStdin) {
  TempDir dir;
  for (const Kind& k : kinds(dir)) {
    SCOPED_TRACE(k.name);
    ASSERT_FALSE(k.bytes.empty());
    const std::string file = dir.write(std::string("data-") + k.name, k.bytes);  // no extension
    const RunResult direct = run_rotavg({"average", file, "--methods", "eu-svd,rva"});
    ASSERT_EQ(direct.exit_code, 0) << direct.err;
    EXPECT_NE(direct.out.find(k.format), std::string::npos) << direct.out;
    {
      Fifo fifo(dir, k.bytes);  // standard input is the pipe
      ASSERT_TRUE(fifo.made());
      const RunResult r = run_rotavg({"average", "-", "--methods", "eu-svd,rva"}, fifo.path());
      EXPECT_EQ(r.exit_code, 0) << r.err;
      EXPECT_EQ(r.out.rfind("-: ", 0), 0u) << r.out;
      EXPECT_EQ(body(r.out), body(direct.out));
    }
    ::unlink((dir.path() / "fifo").c_str());
    {
      Fifo fifo(dir, k.bytes);
      const RunResult r =
          run_rotavg({"average", "/dev/stdin", "--methods", "eu-svd,rva"}, fifo.path());
      EXPECT_EQ(r.exit_code, 0) << r.err;
      EXPECT_EQ(body(r.out), body(direct.out));
    }
    ::unlink((dir.path() / "fifo").c_str());
    {
      Fifo fifo(dir, k.bytes);  // a FIFO named on the command line
      const RunResult r = run_rotavg({"average", fifo.path(), "--methods", "eu-svd,rva"});
      EXPECT_EQ(r.exit_code, 0) << r.err;
      EXPECT_EQ(r.out.rfind(fifo.path() + ": ", 0), 0u) << r.out;
      EXPECT_EQ(body(r.out), body(direct.out));
    }
    ::unlink((dir.path() / "fifo").c_str());
  }
}

TEST(CliArrayPipes, ATruncatedStreamIsRefused) {
  TempDir dir;
  for (const Kind& k : kinds(dir)) {
    SCOPED_TRACE(k.name);
    Fifo fifo(dir, k.bytes.substr(0, k.bytes.size() * 2 / 3));
    const RunResult r = run_rotavg({"average", "-"}, fifo.path());
    EXPECT_EQ(r.exit_code, 2) << r.err;
    EXPECT_EQ(r.signal, 0);
    EXPECT_TRUE(r.out.empty()) << r.out;
    EXPECT_EQ(r.err.rfind("rotavg: <stdin>: ", 0), 0u) << r.err;
    ::unlink((dir.path() / "fifo").c_str());
  }
}

TEST(CliArrayPipes, ABareHdf5FileIsNamed) {
  TempDir dir;
  Fifo fifo(dir, std::string("\x89HDF\r\n\x1a\n", 8) + std::string(600, '\0'));
  const RunResult r = run_rotavg({"average", "-"}, fifo.path());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("<stdin>: an HDF5 file without a MAT-file header"), std::string::npos)
      << r.err;
}

}  // namespace
}  // namespace rotavg::cli_test
