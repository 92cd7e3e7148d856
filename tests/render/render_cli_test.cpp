// `rotavg render` end to end: figures are written, and every kind of bad
// input or option exits 2 with a clear message and leaves no file.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "rotavg/render/image_compare.hpp"
#include "svg_check.hpp"
#include "test_support/read_file.hpp"
#include "test_support/run_program.hpp"

namespace {

namespace fs = std::filesystem;

struct Outcome {
  int code;
  std::string output;  // stdout and stderr
};

// TMPDIR: where the content of a FIFO or device output waits (a test's own
// directory, so that a temporary file left behind is seen).
// `env`: more NAME=VALUE settings for the child.
Outcome run(const std::string& args, const std::string& tmpdir = "", const std::string& env = "") {
  const std::string command =
      "env -u DISPLAY " + (tmpdir.empty() ? std::string() : "TMPDIR=" + tmpdir + " ") +
      (env.empty() ? std::string() : env + " ") + std::string(ROTAVG_EXE) + " " + args + " 2>&1";
  // Through a pipe, as under popen: "-o -" writes to a pipe, not a file.
  const rotavg::test_support::RunResult r =
      rotavg::test_support::run_shell(command, rotavg::test_support::RunOptions().through_pipes());
  return {r.exit_code, r.out};
}

using rotavg::test_support::read_file;

// Occurrences of `what` in `text`.
std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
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
    const Outcome r = run("render " + args, dir_);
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
  EXPECT_TRUE(rotavg::render_test::well_formed_svg_file(dir_ + "/a.svg"));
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

// --confidence draws each average's region: the SVG carries more paths (the
// regions' sections, the cones' lines) and the legend names level and kind.
TEST_F(RenderCli, ConfidenceRegionsAreDrawnAndNamed) {
  const std::string big = dir_ + "/case2.csv";
  ASSERT_EQ(run("generate case2 -n 60 --seed 3 -o " + big).code, 0);
  const std::string common = " --size 640x480 --methods ri-rv,ri-l1";
  ASSERT_EQ(run("render " + big + " -o " + dir_ + "/plain.svg" + common).code, 0);
  const Outcome r = run("render " + big + " -o " + dir_ + "/regions.svg" + common +
                        " --confidence 0.9 --bootstrap 50 --seed 4");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string plain = read_file(dir_ + "/plain.svg"),
                    regions = read_file(dir_ + "/regions.svg");
  EXPECT_GT(count(regions, "<path"), count(plain, "<path") + 100);
  EXPECT_NE(regions.find("Shaded: 90% bootstrap confidence"), std::string::npos);
  EXPECT_EQ(plain.find("confidence"), std::string::npos);
}

// --max-points draws every k-th sample and says so; the averages are of all
// samples (the same --results text as without it). A count below 1 is refused.
TEST_F(RenderCli, MaxPointsThinsTheCloudButNotTheAverages) {
  const std::string big = dir_ + "/case2.csv";
  ASSERT_EQ(run("generate case2 -n 3000 --seed 5 -o " + big).code, 0);
  const std::string common = " --size 640x480 --methods ri-rv --results";
  ASSERT_EQ(run("render " + big + " -o " + dir_ + "/all.svg" + common).code, 0);
  const Outcome r =
      run("render " + big + " -o " + dir_ + "/thin.svg" + common + " --max-points 1000");
  ASSERT_EQ(r.code, 0) << r.output;
  const std::string all = read_file(dir_ + "/all.svg"), thin = read_file(dir_ + "/thin.svg");
  EXPECT_EQ(count(all, "<path") - count(thin, "<path"), 2000u);
  EXPECT_NE(thin.find("Every 3rd of the 3000 samples"), std::string::npos);  // lines wrap
  EXPECT_NE(thin.find("(1000)"), std::string::npos);
  EXPECT_EQ(all.find("Every "), std::string::npos);
  const std::size_t at = all.find("ri-rv: "), at_thin = thin.find("ri-rv: ");
  ASSERT_NE(at, std::string::npos);
  ASSERT_NE(at_thin, std::string::npos);
  EXPECT_EQ(all.substr(at, 60), thin.substr(at_thin, 60));
  for (const char* bad : {"0", "1e5", "-3"}) {
    const Outcome refused = run("render " + data_ + " -o " + dir_ + "/x.png --max-points " + bad);
    EXPECT_EQ(refused.code, 2) << refused.output;
    EXPECT_NE(refused.output.find(std::string("--max-points: expected a whole number of at least "
                                              "1, not ") +
                                  bad),
              std::string::npos)
        << refused.output;
    EXPECT_FALSE(fs::exists(dir_ + "/x.png"));
  }
}

// The samples flagged as outliers of the samples averaged are crossed (as in the
// window), at --outlier-level; --no-outliers leaves the crosses out. The clean pendulum
// has none; three rotations far off its swing are its three.
TEST_F(RenderCli, FlaggedOutliersAreCrossedUnlessAskedNotTo) {
  const std::string pendulum = dir_ + "/pendulum.csv";
  ASSERT_EQ(run("generate pendulum -o " + pendulum).code, 0);
  const std::string common = " --size 640x480 --methods ri-rv";
  const std::string crimson = "rgb(204,0,51)";  // the crosses' strokes and their swatch
  ASSERT_EQ(run("render " + pendulum + " -o " + dir_ + "/clean.svg" + common).code, 0);
  EXPECT_EQ(count(read_file(dir_ + "/clean.svg"), crimson), 0u);
  std::ofstream(pendulum, std::ios::app) << "0,1,0,0,100,100\n"
                                         << "0,0,0,1,101,101\n"
                                         << "0.5,0.5,0.5,0.5,102,102\n";
  ASSERT_EQ(run("render " + pendulum + " -o " + dir_ + "/crossed.svg" + common).code, 0);
  const std::string crossed = read_file(dir_ + "/crossed.svg");
  EXPECT_NE(crossed.find(">3 outliers, crossed</text>"), std::string::npos);
  EXPECT_EQ(count(crossed, crimson), 4 * 3 + 1u);  // four arms a cross (issue 29)
  ASSERT_EQ(
      run("render " + pendulum + " -o " + dir_ + "/plain.svg" + common + " --no-outliers").code, 0);
  const std::string plain = read_file(dir_ + "/plain.svg");
  EXPECT_EQ(count(plain, crimson), 0u);
  EXPECT_EQ(plain.find("outliers, crossed"), std::string::npos);
  // The level is the one asked for.
  ASSERT_EQ(
      run("render " + pendulum + " -o " + dir_ + "/loose.svg" + common + " --outlier-level 0.2")
          .code,
      0);
  EXPECT_NE(read_file(dir_ + "/loose.svg").find("set level 0.2<"), std::string::npos);
  const Outcome bad =
      run("render " + pendulum + " -o " + dir_ + "/bad.svg" + common + " --outlier-level 2");
  EXPECT_EQ(bad.code, 2) << bad.output;
  EXPECT_NE(bad.output.find("--outlier-level: must be between 0 and 1"), std::string::npos)
      << bad.output;
  EXPECT_FALSE(fs::exists(dir_ + "/bad.svg"));
}

// --ball auto (the default) draws the pi ball for a cloud reaching pi/2 and
// frames a smaller cloud without it: the same pixels as --ball show / hide.
TEST_F(RenderCli, BallAutoFollowsTheCloudRadius) {
  auto bytes = [&](const std::string& name) { return read_file(dir_ + "/" + name); };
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
  expect_usage_error(data_ + out + " --point-size 0", "--point-size 0: expected a number above 0");
  expect_usage_error(data_ + out + " --ball maybe", "--ball maybe: expected auto, show or hide");
  expect_usage_error(data_ + out + " --confidence 1.5", "--confidence: the level must be");
  expect_usage_error(data_ + out + " --bootstrap 10", "--bootstrap");
  expect_usage_error(data_ + out + " --confidence 0.9 --bootstrap 0", "at least 1 replicate");
  expect_usage_error(data_ + " -o /nonexistent-dir/fig.png", "does not exist");
  expect_usage_error(data_ + " -o " + dir_, "is a directory");
}

TEST_F(RenderCli, X11WithoutDisplayExits2) {
  expect_usage_error(data_ + " -o " + dir_ + "/fig.png --backend x11", "DISPLAY");
  // A DISPLAY nobody answers at: VTK would abort the process.
  const Outcome r =
      run("render " + data_ + " -o " + dir_ + "/fig.png --backend x11", dir_, "DISPLAY=:9876");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("--backend x11: the x11 backend cannot connect to the X server at "
                          "DISPLAY=:9876"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(files(), 1u);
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

// Hostile option values: each is exit 2 with a message naming the option,
// never a crash, a VTK error print or a file left behind.
TEST_F(RenderCli, HostileSizesAreRefused) {
  const std::string out = " -o " + dir_ + "/fig.png";
  for (const char* size :
       {"100000x100000", "1x1", "15x100", "100x8193", "0x0", "-100x100", "+100x100", "' 100x100'",
        "100x100x100", "99999999999999999999x100", "1e3x100", "nanxnan", "x", "''", "100X"})
    expect_usage_error(data_ + out + " --size " + size, "--size");
  const Outcome r = run("render " + data_ + out + " --size 100000x100000", dir_);
  EXPECT_NE(r.output.find("each side must be a whole number from 16 to 8192"), std::string::npos)
      << r.output;
}

TEST_F(RenderCli, HostileNumbersAreRefused) {
  const std::string out = " -o " + dir_ + "/fig.png";
  for (const char* v : {"nan", "inf", "-inf", "-1", "0", "1e308", "101"})
    expect_usage_error(data_ + out + " --point-size " + v, "--point-size");
  for (const char* v : {"nan", "inf", "0", "-2", "1e300", "101"})
    expect_usage_error(data_ + out + " --axis-length " + v, "--axis-length");
  expect_usage_error(data_ + out + " --point-size 1e308",
                     "--point-size 1e+308: expected a number above 0 and at most 100 (pixels)");
  for (const char* camera : {"nan,0,0,0,0,0,0,0,1", "inf,0,0,0,0,0,0,0,1", "1e400,0,0,0,0,0,0,0,1",
                             "1,2,3,4,5,6,7,8,9,10", "1,2,3,4,5,6,7,8", "''", "10,0,0,0,0,0,0,0,1,",
                             "a,b,c,d,e,f,g,h,i"})
    expect_usage_error(data_ + out + " --camera " + camera, "--camera");
  // Far away: refused by the bound, not misreported as a parallel up vector.
  expect_usage_error(data_ + out + " --camera 1e300,0,0,0,0,0,0,0,1", "within 1e6 of the origin");
  expect_usage_error(data_ + out + " --camera 1e200,1e200,1e200,0,0,0,0,0,1",
                     "within 1e6 of the origin");
  expect_usage_error(data_ + out + " --camera 10,0,0,0,0,0,0,0,0", "up vector is zero");
  expect_usage_error(data_ + out + " --camera 10,0,0,0,0,0,1,0,0", "parallel");
}

// --lens (what the GUI's exports give with --camera): a number in range, and
// only with --camera.
TEST_F(RenderCli, BadLensesAreRefused) {
  const std::string out = " -o " + dir_ + "/fig.png --camera 10,0,0,0,0,0,0,0,1";
  for (const char* lens :
       {"perspective:0", "perspective:180", "perspective:nan", "parallel:0", "parallel:-1",
        "parallel:1e7", "parallel:", "fisheye:30", "30", "perspective:30x", "''"})
    expect_usage_error(data_ + out + " --lens " + lens, "--lens");
  expect_usage_error(data_ + " -o " + dir_ + "/fig.png --lens parallel:1", "needs --camera");
  for (const char* lens : {"perspective:35.3", "parallel:0.8"}) {
    const Outcome r = run("render " + data_ + out + " --size 200x150 --lens " + lens);
    EXPECT_EQ(r.code, 0) << lens << "\n" << r.output;
  }
}

TEST_F(RenderCli, FarCameraAndTinyUpVectorRender) {
  for (const char* camera : {"1e5,1e5,1e5,0,0,0,0,0,1", "1e6,0,0,0,0,0,0,0,1",
                             "10,0,0,0,0,0,0,0,1e-200", "10,0,0,0,0,0,0,1e300,1e300"}) {
    const Outcome r =
        run("render " + data_ + " -o " + dir_ + "/far.png --size 200x150 --camera " + camera);
    EXPECT_EQ(r.code, 0) << camera << "\n" << r.output;
    EXPECT_EQ(r.output, "") << camera;  // no VTK message either
  }
}

TEST_F(RenderCli, EmptyAndUnknownEnumValuesAreRefused) {
  const std::string out = " -o " + dir_ + "/fig.png";
  expect_usage_error(data_ + out + " --view ''", "unknown view ''");
  expect_usage_error(data_ + out + " --view ISO", "unknown view 'ISO'");
  expect_usage_error(data_ + out + " --color-by ''", "unknown colouring ''");
  expect_usage_error(data_ + out + " --color-by residual:", "residual");
  expect_usage_error(data_ + out + " --backend ''", "unknown backend ''");
  expect_usage_error(data_ + out + " --ball ''", "--ball : expected auto, show or hide");
  expect_usage_error(data_ + out + " --format ''", "--format");
  expect_usage_error(data_ + out + " --methods ' '", "--methods: unknown method ' '");
  expect_usage_error(data_ + out + " --methods ALL", "--methods: unknown method 'ALL'");
}

TEST_F(RenderCli, BadOutputPathsAreRefused) {
  expect_usage_error(data_ + " -o ''", "-o '': not a file name (empty)");
  expect_usage_error(data_ + " -o " + dir_ + "/", "not a file name (ends with '/')");
  expect_usage_error(data_ + " -o " + dir_ + "/fig.jpg",
                     "'.jpg' is not a figure format (png, svg, pdf, eps)");
  expect_usage_error(data_ + " -o " + dir_ + "/missing/fig.png",
                     "directory " + dir_ + "/missing does not exist");
  expect_usage_error(data_ + " -o " + data_ + "/fig.png", data_ + " is not a directory");
  expect_usage_error(data_ + " -o " + dir_ + "/" + std::string(300, 'a') + ".png",
                     "File name too long");
  fs::create_directory(dir_ + "/sub.png");
  fs::create_symlink("sub.png", dir_ + "/link.png");
  const Outcome r = run("render " + data_ + " -o " + dir_ + "/sub.png", dir_);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find(dir_ + "/sub.png: is a directory"), std::string::npos) << r.output;
  const Outcome l = run("render " + data_ + " -o " + dir_ + "/link.png", dir_);
  EXPECT_EQ(l.code, 2);
  EXPECT_NE(l.output.find("is a symbolic link to a directory"), std::string::npos) << l.output;
  EXPECT_TRUE(fs::is_empty(dir_ + "/sub.png"));
  EXPECT_EQ(files(), 3u);
}

// Found only when the temporary file cannot be made (even root cannot create
// files in /proc): exit 2 after the data was read, nothing left anywhere.
TEST_F(RenderCli, DirectoryThatRefusesNewFilesIsAnError) {
  const Outcome r = run("render " + data_ + " -o /proc/rotavg-fig.png --size 100x100", dir_);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("/proc/rotavg-fig.png: cannot create a temporary file in /proc"),
            std::string::npos)
      << r.output;
  EXPECT_EQ(files(), 1u);
}

TEST_F(RenderCli, TheInputFileIsNotReplaced) {
  const std::string before = read_file(data_);
  expect_usage_error(data_ + " -o " + data_ + " --format png",
                     "-o " + data_ + ": is the input file " + data_);
  fs::create_symlink("case3.csv", dir_ + "/alias.png");
  const Outcome r = run("render " + data_ + " -o " + dir_ + "/alias.png", dir_);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("is the input file"), std::string::npos) << r.output;
  EXPECT_EQ(read_file(data_), before);
}

TEST_F(RenderCli, UnwritableDirectoryIsRefused) {
  if (::geteuid() == 0) GTEST_SKIP() << "root may write anywhere";
  fs::create_directory(dir_ + "/ro");
  fs::permissions(dir_ + "/ro", fs::perms::owner_read | fs::perms::owner_exec);
  const Outcome r = run("render " + data_ + " -o " + dir_ + "/ro/fig.png", dir_);
  fs::permissions(dir_ + "/ro", fs::perms::owner_all);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("is not writable"), std::string::npos) << r.output;
  EXPECT_TRUE(fs::is_empty(dir_ + "/ro"));
}

TEST_F(RenderCli, SymlinkIsWrittenThrough) {
  std::ofstream(dir_ + "/target.png") << "old";
  fs::create_symlink("target.png", dir_ + "/link.png");
  const Outcome r = run("render " + data_ + " -o " + dir_ + "/link.png --size 200x150", dir_);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(fs::is_symlink(dir_ + "/link.png"));
  EXPECT_EQ(fs::read_symlink(dir_ + "/link.png"), fs::path("target.png"));
  const auto im = rotavg::render::read_png(dir_ + "/target.png");
  EXPECT_EQ(im.width, 200);
  // A dangling link: its target is created.
  fs::create_symlink("new.svg", dir_ + "/dangling.svg");
  const Outcome d = run("render " + data_ + " -o " + dir_ + "/dangling.svg --size 200x150", dir_);
  ASSERT_EQ(d.code, 0) << d.output;
  EXPECT_TRUE(fs::is_symlink(dir_ + "/dangling.svg"));
  EXPECT_TRUE(rotavg::render_test::well_formed_svg_file(dir_ + "/new.svg"));
  EXPECT_EQ(files(), 5u);  // data, target, link, dangling link, its new target
}

TEST_F(RenderCli, FifoIsWrittenInPlace) {
  const std::string pipe = dir_ + "/pipe.svg";
  ASSERT_EQ(::mkfifo(pipe.c_str(), 0600), 0);
  std::string received;
  std::thread reader([&] { received = read_file(pipe); });
  const Outcome r = run("render " + data_ + " -o " + pipe + " --size 200x150", dir_);
  if (r.code != 0) std::ofstream(pipe) << "";  // let the reader finish
  reader.join();
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(rotavg::render_test::well_formed_xml(received));
  struct stat st {};
  ASSERT_EQ(::lstat(pipe.c_str(), &st), 0);
  EXPECT_TRUE(S_ISFIFO(st.st_mode));
  EXPECT_EQ(files(), 2u);  // no temporary file left in TMPDIR (= dir_)
}

TEST_F(RenderCli, CharacterDevicesAreWrittenInPlace) {
  const Outcome r = run("render " + data_ + " -o /dev/null --size 200x150", dir_);
  EXPECT_EQ(r.code, 0) << r.output;
  EXPECT_EQ(r.output, "");
  struct stat st {};
  ASSERT_EQ(::lstat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  const Outcome svg = run("render " + data_ + " -o /dev/null --format svg --size 200x150", dir_);
  EXPECT_EQ(svg.code, 0) << svg.output;
  // A device that cannot take the figure: exit 2, and the content waiting in
  // TMPDIR is gone.
  const Outcome full = run("render " + data_ + " -o /dev/full --size 200x150", dir_);
  EXPECT_EQ(full.code, 2) << full.output;
  EXPECT_NE(full.output.find("/dev/full: write failed: No space left on device"), std::string::npos)
      << full.output;
  ASSERT_EQ(::lstat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
  EXPECT_EQ(files(), 1u);
}

TEST_F(RenderCli, StandardOutputIsWrittenInPlace) {
  // Standard output is the test's pipe: "-" and /dev/stdout (a link to it).
  for (const char* out : {"-", "/dev/stdout"}) {
    const Outcome r = run("render " + data_ + " -o " + out + " --format svg --size 200x150", dir_);
    EXPECT_EQ(r.code, 0) << out;
    EXPECT_TRUE(rotavg::render_test::well_formed_xml(r.output)) << out;
  }
  EXPECT_EQ(files(), 1u);
}

TEST_F(RenderCli, TitlesMustBeText) {
  const std::string out = " -o " + dir_ + "/fig.svg --size 200x150";
  expect_usage_error(data_ + out + " --title 'ab\xFF'",
                     "--title: invalid UTF-8 byte 0xFF at byte 2");
  expect_usage_error(data_ + out + " --title '\xC3('",
                     "--title: invalid UTF-8 byte 0xC3 at byte 0");
  expect_usage_error(data_ + out + " --title \"$(printf 'a\\001b')\"",
                     "--title: control character U+0001 at byte 1");
  // Text the SVG must escape, and no title at all: well-formed.
  for (const char* title : {"'a < b & c > \"d\" ]]> &amp;'", "''", "'\xCF\x86 = \xCE\xB8 n'"}) {
    const Outcome r = run("render " + data_ + out + " --title " + title, dir_);
    ASSERT_EQ(r.code, 0) << title << "\n" << r.output;
    EXPECT_EQ(r.output, "") << title;
    EXPECT_TRUE(rotavg::render_test::well_formed_svg_file(dir_ + "/fig.svg")) << title;
  }
}

TEST_F(RenderCli, DefaultTitleFromANonUtf8FileNameIsRepaired) {
  const std::string latin1 = dir_ + "/caf\xE9.csv";
  fs::copy_file(data_, latin1);
  const Outcome r = run("render '" + latin1 + "' -o " + dir_ + "/fig.svg --size 200x150", dir_);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_TRUE(rotavg::render_test::well_formed_svg_file(dir_ + "/fig.svg"));
  const std::string svg = read_file(dir_ + "/fig.svg");
  EXPECT_NE(svg.find("caf\xEF\xBF\xBD.csv (3 rotations)"), std::string::npos);
}

TEST_F(RenderCli, SmallestSizeRendersWithoutVtkMessages) {
  for (const char* ext : {"png", "svg", "pdf", "eps"}) {
    const std::string path = dir_ + "/small." + ext;
    const Outcome r = run("render " + data_ + " -o " + path + " --size 16x16 --results", dir_);
    EXPECT_EQ(r.code, 0) << ext << "\n" << r.output;
    EXPECT_EQ(r.output, "") << ext;
    if (std::string(ext) == "svg") {
      EXPECT_TRUE(rotavg::render_test::well_formed_svg_file(path));
    }
  }
}

}  // namespace
