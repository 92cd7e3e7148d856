// "-" reads standard input, both a redirected file and a pipe.
#include <fcntl.h>
#include <unistd.h>

#include <thread>

#include "io_test_util.hpp"

namespace {

// Points fd 0 at `fd` for the lifetime of the object.
class StdinFrom {
 public:
  explicit StdinFrom(int fd) : saved_(::dup(STDIN_FILENO)) { ::dup2(fd, STDIN_FILENO); }
  ~StdinFrom() {
    ::dup2(saved_, STDIN_FILENO);
    ::close(saved_);
  }

 private:
  int saved_;
};

const std::string kText = "qx,qy,qz,qw\n0,0,0,1\n0,1,0,0\n";

void expect_two_rows(const rotavg::io::ReadResult& r) {
  EXPECT_EQ(r.path, "-");
  EXPECT_EQ(r.format, "quat-xyzw");
  ASSERT_EQ(r.set.size(), 2u);
  EXPECT_NEAR(r.set.rotations[0].w(), 1.0, 1e-15);
  EXPECT_NEAR(r.set.rotations[1].y(), 1.0, 1e-15);
}

TEST(ReadStdin, RedirectedFile) {
  iotest::TempDir dir;
  const int fd = ::open(dir.write("in.csv", kText).c_str(), O_RDONLY);
  ASSERT_GE(fd, 0);
  {
    StdinFrom redirect(fd);
    expect_two_rows(rotavg::io::read_rotations("-"));
  }
  ::close(fd);
}

TEST(ReadStdin, PipeAndErrorsNameStdin) {
  for (const std::string& text : {kText, std::string("qw,qx,qy,qz\n1,0,0\n")}) {
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    std::thread writer([&] {
      for (std::size_t off = 0; off < text.size();) {
        const ssize_t n = ::write(fds[1], text.data() + off, text.size() - off);
        if (n <= 0) break;
        off += static_cast<std::size_t>(n);
      }
      ::close(fds[1]);
    });
    {
      StdinFrom redirect(fds[0]);
      if (text == kText) {
        expect_two_rows(rotavg::io::read_rotations("-"));
      } else {
        try {
          rotavg::io::read_rotations("-");
          ADD_FAILURE() << "no error";
        } catch (const rotavg::io::InputError& e) {
          EXPECT_EQ(e.file, "<stdin>");
          EXPECT_EQ(e.line, 2);
        }
      }
    }
    writer.join();
    ::close(fds[0]);
  }
}

}  // namespace
