// `rotavg render` end to end: figures are written, and every kind of bad
// input or option exits 2 with a clear message and leaves no file.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "rotavg/render/image_compare.hpp"

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int code;
  std::string output;  // stdout and stderr
};

Outcome run(const std::string& args) {
  const std::string command = "env -u DISPLAY " + std::string(ROTAVG_EXE) + " " + args + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  const int status = pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

class RenderCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::string(ROTAVG_TEST_TMP) + "/" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    data_ = dir_ + "/case3.csv";
    std::ofstream(data_) << "qw,qx,qy,qz\n0.8660254037844387,0.5,0,0\n"
                            "0.7071067811865476,0,0.7071067811865475,0\n0,0,0,1\n";
  }
  std::size_t files() const {
    return std::size_t(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()));
  }
  // Exit 2, the message contains `what`, and only the data file remains.
  void expect_usage_error(const std::string& args, const std::string& what) {
    const Outcome r = run("render " + args);
    EXPECT_EQ(r.code, 2) << args << "\n" << r.output;
    EXPECT_NE(r.output.find(what), std::string::npos) << args << "\n" << r.output;
    EXPECT_EQ(files(), 1u) << args << ": a file was left behind";
  }
  std::string dir_, data_;
};

TEST_F(RenderCli, WritesPngOfTheRequestedSize) {
  const Outcome r = run("render " + data_ + " -o " + dir_ + "/fig.png --size 400x300 --view +x");
  ASSERT_EQ(r.code, 0) << r.output;
  const auto im = rotavg::render::read_png(dir_ + "/fig.png");
  EXPECT_EQ(im.width, 400);
  EXPECT_EQ(im.height, 300);
  EXPECT_EQ(files(), 2u);
}

TEST_F(RenderCli, VectorFormatsFromFlagOrExtension) {
  ASSERT_EQ(run("render " + data_ + " -o " + dir_ + "/a.svg --size 320x240").code, 0);
  ASSERT_EQ(run("render " + data_ + " -o " + dir_ + "/b --format pdf --size 320x240").code, 0);
  ASSERT_EQ(run("render " + data_ + " --format quat-wxyz --format eps -o " + dir_ +
                "/c.eps --size 320x240 --methods ri-rv,qaa --color-by residual:qaa")
                .code,
            0);
  std::ifstream b(dir_ + "/b");
  std::string head(4, '\0');
  b.read(head.data(), 4);
  EXPECT_EQ(head, "%PDF");
  EXPECT_EQ(files(), 4u);
}

TEST_F(RenderCli, EmptyMethodSelectionAndExplicitCamera) {
  EXPECT_EQ(run("render " + data_ + " -o " + dir_ + "/a.png --size 200x150 --methods none").code,
            0);
  EXPECT_EQ(run("render " + data_ + " -o " + dir_ +
                "/b.png --size 200x150 --camera 10,0,0,0,0,0,0,0,1 --title 'T' --results")
                .code,
            0);
  EXPECT_EQ(files(), 3u);
}

// --ball auto (the default) draws the pi ball for a cloud reaching pi/2 and
// frames a smaller cloud without it: the same pixels as --ball show / hide.
TEST_F(RenderCli, BallAutoFollowsTheCloudRadius) {
  auto bytes = [&](const std::string& name) {
    std::ifstream in(dir_ + "/" + name, std::ios::binary);
    return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  };
  const std::string small = dir_ + "/small.csv";  // angles up to 0.3 rad
  std::ofstream(small) << "rx,ry,rz\n0.1,0,0\n0,0.2,0\n0,0,0.3\n";
  for (const char* ball : {"auto", "show", "hide"}) {
    ASSERT_EQ(run("render " + small + " -o " + dir_ + "/small-" + ball +
                  ".png --size 200x150 --ball " + ball)
                  .code,
              0);
    ASSERT_EQ(run("render " + data_ + " -o " + dir_ + "/big-" + ball +
                  ".png --size 200x150 --ball " + ball)
                  .code,
              0);
  }
  EXPECT_EQ(bytes("small-auto.png"), bytes("small-hide.png"));
  EXPECT_NE(bytes("small-auto.png"), bytes("small-show.png"));
  EXPECT_EQ(bytes("big-auto.png"), bytes("big-show.png"));  // case 3 reaches pi
  EXPECT_NE(bytes("big-auto.png"), bytes("big-hide.png"));
  ASSERT_EQ(run("render " + data_ + " -o " + dir_ + "/no-ball.png --size 200x150 --no-ball").code,
            0);
  EXPECT_EQ(bytes("no-ball.png"), bytes("big-hide.png"));
}

TEST_F(RenderCli, BadOptionsExit2AndWriteNothing) {
  const std::string out = " -o " + dir_ + "/fig.png";
  expect_usage_error(data_ + out + " --size 0x100", "--size");
  expect_usage_error(data_ + out + " --size 9000x100", "--size");
  expect_usage_error(data_ + out + " --size big", "--size");
  expect_usage_error(data_ + out + " --methods ri-rv,nope", "nope");
  expect_usage_error(data_ + out + " --view top", "unknown view 'top'");
  expect_usage_error(data_ + out + " --color-by residual:nope", "nope");
  expect_usage_error(data_ + out + " --color-by hue", "hue");
  expect_usage_error(data_ + out + " --camera 1,2,3", "--camera");
  expect_usage_error(data_ + out + " --camera 0,0,0,0,0,0,0,0,1", "camera");
  expect_usage_error(data_ + out + " --backend egl", "egl");
  expect_usage_error(data_ + out + " --format jpg", "jpg");
  expect_usage_error(data_ + out + " --format svg", "does not match");
  expect_usage_error(data_ + out + " --point-size 0", "point size");
  expect_usage_error(data_ + out + " --ball maybe", "--ball maybe: expected auto, show or hide");
  expect_usage_error(data_ + " -o /nonexistent-dir/fig.png", "does not exist");
  expect_usage_error(data_ + " -o " + dir_, "is a directory");
}

TEST_F(RenderCli, X11WithoutDisplayExits2) {
  expect_usage_error(data_ + " -o " + dir_ + "/fig.png --backend x11", "DISPLAY");
}

TEST_F(RenderCli, BadInputExits2WithFileLineColumn) {
  const std::string bad = dir_ + "/bad.csv";
  std::ofstream(bad) << "qw,qx,qy,qz\n1,0,0,0\n1,zero,0,0\n";
  const Outcome r = run("render " + bad + " -o " + dir_ + "/fig.png");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(bad + ":3:"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir_ + "/fig.png"));
  const Outcome missing = run("render " + dir_ + "/missing.csv -o " + dir_ + "/fig.png");
  EXPECT_EQ(missing.code, 2) << missing.output;
  EXPECT_FALSE(fs::exists(dir_ + "/fig.png"));
}

}  // namespace
