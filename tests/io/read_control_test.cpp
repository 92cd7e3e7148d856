// io::ReadControl: progress on the caller's thread up to 1, and cancellation
// of a file read and of a wait on a silent pipe.
#include <chrono>
#include <thread>

#include "io_test_util.hpp"
#include "pipe_util.hpp"

namespace {

using rotavg::io::ReadControl;

// A quat-wxyz file of `n` rows (about 90 bytes each).
std::string big_file(const iotest::TempDir& dir, int n) {
  std::string text = "qw,qx,qy,qz\n";
  for (const auto& q : iotest::random_rotations(n, 3)) {
    text += iotest::join({q.w(), q.x(), q.y(), q.z()}) + "\n";
  }
  return dir.write("big.csv", text);
}

TEST(ReadControl, ProgressRisesToOneOnTheCallersThread) {
  iotest::TempDir dir;
  const std::string path = big_file(dir, 60000);  // > 1 MiB: two threads
  std::vector<double> seen;
  bool other_thread = false;
  const auto me = std::this_thread::get_id();
  ReadControl control;
  control.progress = [&](double f) {
    seen.push_back(f);
    other_thread = other_thread || std::this_thread::get_id() != me;
  };
  const rotavg::io::ReadResult r = rotavg::io::read_rotations(path, {}, control);
  EXPECT_EQ(r.set.size(), 60000u);
  EXPECT_FALSE(other_thread);
  ASSERT_GT(seen.size(), 3u);
  for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i], seen[i - 1]) << i;
  EXPECT_GE(seen.front(), 0.0);
  EXPECT_EQ(seen.back(), 1.0);
  // The same set as without a control.
  const rotavg::io::ReadResult plain = rotavg::io::read_rotations(path);
  for (std::size_t i = 0; i < r.set.size(); ++i) {
    ASSERT_EQ(r.set.rotations[i].coeffs(), plain.set.rotations[i].coeffs()) << i;
  }
}

TEST(ReadControl, CancelStopsAFileRead) {
  iotest::TempDir dir;
  const std::string path = big_file(dir, 60000);
  std::atomic<bool> cancel{false};
  ReadControl control;
  control.cancel = &cancel;
  int calls = 0;
  control.progress = [&](double) {
    if (++calls == 2) cancel = true;
  };
  EXPECT_THROW(rotavg::io::read_rotations(path, {}, control), rotavg::io::ReadCancelled);
  EXPECT_LT(calls, 10);  // it stopped within a block or two
  // Cancelled before it starts: not even opened.
  EXPECT_THROW(rotavg::io::read_rotations(dir.path("missing.csv"), {}, control),
               rotavg::io::ReadCancelled);
}

TEST(ReadControl, CancelStopsAWaitOnASilentPipe) {
  iotest::Pipe pipe("qw,qx,qy,qz\n1,0,0,0\n", 4096, /*hold=*/true);
  std::atomic<bool> cancel{false};
  ReadControl control;
  control.cancel = &cancel;
  std::thread canceller([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    cancel = true;
  });
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_THROW(rotavg::io::read_rotations(pipe.path(), {}, control), rotavg::io::ReadCancelled);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_GE(s, 0.15);
  EXPECT_LT(s, 2.0);
  canceller.join();
  pipe.stop();
}

TEST(ReadControl, ErrorsAreTheReadersWithOrWithoutAControl) {
  iotest::TempDir dir;
  const std::string path = dir.write("bad.csv", "qw,qx,qy,qz\n1,0,0,0\n1,0,zz,0\n");
  std::atomic<bool> cancel{false};
  ReadControl control;
  control.cancel = &cancel;
  control.progress = [](double) {};
  for (const ReadControl& c : {ReadControl{}, control}) {
    try {
      rotavg::io::read_rotations(path, {}, c);
      ADD_FAILURE() << "accepted";
    } catch (const rotavg::io::InputError& e) {
      EXPECT_EQ(std::string(e.what()), path + ":3:5: malformed number 'zz' in field 3 (qy)");
    }
  }
}

}  // namespace
