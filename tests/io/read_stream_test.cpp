// Pipes and devices are read as they arrive: endless binary input is refused
// after its first block, an endless line once it passes the limit, and an
// earlier problem in the text still comes first.
#include <chrono>

#include "io_test_util.hpp"
#include "pipe_util.hpp"

namespace {

using namespace std::string_literals;
using rotavg::io::InputError;

InputError error_reading(const std::string& path) {
  try {
    rotavg::io::read_rotations(path);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << path << " accepted";
  return InputError("", 0, 0, "");
}

double seconds_since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

TEST(ReadStream, EndlessDevicesAreRefusedAtOnce) {
  for (const char* device : {"/dev/zero", "/dev/urandom"}) {
    SCOPED_TRACE(device);
    const auto t0 = std::chrono::steady_clock::now();
    const InputError e = error_reading(device);
    EXPECT_LT(seconds_since(t0), 5.0);
    EXPECT_EQ(e.file, device);
    // Random bytes may make a first line of text (then an error in it), so
    // only a position is sure.
    EXPECT_GE(e.line, 1) << e.what();
  }
  // NUL at the very first byte of /dev/zero.
  const InputError z = error_reading("/dev/zero");
  EXPECT_EQ(std::string(z.what()), "/dev/zero:1:1: binary data (NUL byte), not a text table");
}

TEST(ReadStream, EndlessBinaryOrLinePipeIsRefusedEarly) {
  {
    iotest::Pipe junk("rx,ry,rz\n0,0,0.1\n\x01\x02\xfe\xff"s, 65536, false, true);
    const InputError e = error_reading(junk.path());
    EXPECT_EQ(e.line, 3) << e.what();
    EXPECT_EQ(e.column, 3) << e.what();
  }
  {
    // One line that never ends: refused as it passes 64 KiB, not read to the end of memory.
    iotest::Pipe line(std::string(65536, '1'), 65536, false, true);
    const InputError e = error_reading(line.path());
    EXPECT_EQ(e.line, 1) << e.what();
    EXPECT_EQ(e.column, 65537) << e.what();
    EXPECT_NE(e.message.find("line longer than 65536 bytes"), std::string::npos) << e.what();
  }
  for (std::size_t piece : {std::size_t(1000), std::size_t(65536)}) {
    // A long line after a good one, whether its end comes in the same read or not.
    iotest::Pipe line("0,0,0.1\n" + std::string(100000, '1') + ",0,0\n0,0,0.1\n", piece, true);
    const InputError e = error_reading(line.path());
    EXPECT_EQ(e.line, 2) << e.what();
    EXPECT_EQ(e.column, 65537) << e.what();
    EXPECT_NE(e.message.find("line longer than 65536 bytes"), std::string::npos) << e.what();
  }
  {
    // A long comment line too.
    iotest::Pipe line("# " + std::string(70000, 'x'), 1000, true);
    EXPECT_EQ(error_reading(line.path()).line, 1);
    line.stop();
  }
}

TEST(ReadStream, AnEarlierProblemComesFirst) {
  {
    iotest::Pipe p("rx,ry,rz\n0,x,0\n\0\n"s, 3);
    const InputError e = error_reading(p.path());
    EXPECT_EQ(e.line, 2) << e.what();
    EXPECT_NE(e.message.find("malformed number 'x'"), std::string::npos) << e.what();
  }
  {
    iotest::Pipe p("rx,ry,rz\n0,0,0\n\0\n0,x\n"s, 3);
    const InputError e = error_reading(p.path());
    EXPECT_EQ(e.line, 3) << e.what();
    EXPECT_EQ(e.column, 1) << e.what();
  }
  {
    // Nothing but junk: the junk, not "empty input".
    iotest::Pipe p("\0\0\0"s, 1);
    EXPECT_NE(error_reading(p.path()).message.find("NUL"), std::string::npos);
  }
  {
    // Only a header before the junk: still the junk.
    iotest::Pipe p("qw,qx,qy,qz\n\xff"s, 1);
    EXPECT_EQ(error_reading(p.path()).line, 2);
  }
}

TEST(ReadStream, APipeReadsWhatTheFileReads) {
  std::string text = "label,qw,qx,qy,qz,weight\n";
  const auto q = iotest::random_rotations(30000, 5);
  for (std::size_t i = 0; i < q.size(); ++i) {
    text += "s" + std::to_string(i) + "," +
            iotest::join({q[i].w(), q[i].x(), q[i].y(), q[i].z(), double(i % 7)}) + "\n";
  }
  iotest::TempDir dir;
  rotavg::io::ReadOptions o;
  o.weights_column = "weight";
  const rotavg::io::ReadResult file = rotavg::io::read_rotations(dir.write("t.csv", text), o);
  iotest::Pipe pipe(text, 4093);
  const rotavg::io::ReadResult piped = rotavg::io::read_rotations(pipe.path(), o);
  ASSERT_EQ(piped.set.size(), file.set.size());
  for (std::size_t i = 0; i < file.set.size(); ++i) {
    ASSERT_EQ(piped.set.rotations[i].coeffs(), file.set.rotations[i].coeffs()) << i;
  }
  EXPECT_EQ(piped.set.weights, file.set.weights);
  EXPECT_EQ(piped.set.labels, file.set.labels);
}

}  // namespace
