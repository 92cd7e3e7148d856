// `rotavg plot` end to end: figures of every --y kind are written, vector
// figures carry the axis titles as text, and bad options exit 2 with a clear
// message and leave no file.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "rotavg/render/image_compare.hpp"
#include "run_rotavg.hpp"
#include "svg_check.hpp"
#include "test_support/read_file.hpp"

namespace {

namespace fs = std::filesystem;
using rotavg::cli_test::run_rotavg;

std::string slurp(const std::string& path) { return rotavg::test_support::read_file(path); }

class PlotCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::string(ROTAVG_TEST_TMP) + "/plot-" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  std::string out(const std::string& name) const { return dir_ + "/" + name; }
  void expect_usage_error(std::vector<std::string> args, const std::string& what) {
    args.insert(args.begin(), {"plot", ROTAVG_PENDULUM, "-o", out("p.png")});
    const auto r = run_rotavg(args);
    std::string all;
    for (const auto& a : args) all += a + " ";
    EXPECT_EQ(r.exit_code, 2) << all << "\n" << r.err;
    EXPECT_NE(r.err.find(what), std::string::npos) << all << "\n" << r.err;
    EXPECT_TRUE(fs::is_empty(dir_)) << all << ": a file was left behind";
  }
  std::string dir_;
};

TEST_F(PlotCli, DefaultIsTheAngleAboutTheRiRvAxis) {
  const auto r = run_rotavg({"plot", ROTAVG_PENDULUM, "-o", out("p.svg"), "--size", "800x500"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string svg = slurp(out("p.svg"));
  EXPECT_TRUE(rotavg::render_test::well_formed_xml(svg));
  EXPECT_NE(svg.find(">angle about the ri-rv axis (°)<"), std::string::npos);
  EXPECT_NE(svg.find(">pendulum.csv (2093 rotations)<"), std::string::npos);
  EXPECT_NE(svg.find("<polyline"), std::string::npos);
}

TEST_F(PlotCli, EveryYKindAndFormat) {
  const std::vector<std::vector<std::string>> cases{
      {"--y", "angle", "-o", out("angle.png")},
      {"--y", "angle-about:0,-2,0", "--x", "index", "-o", out("axis.pdf")},
      {"--y", "angle-about:eu-svd", "-o", out("method.eps")},
      {"--y", "residual:ri-rv", "--size", "1600x1000", "-o", out("residual.png")},
  };
  for (auto args : cases) {
    args.insert(args.begin(), {"plot", ROTAVG_PENDULUM});
    const auto r = run_rotavg(args);
    EXPECT_EQ(r.exit_code, 0) << args.back() << "\n" << r.err;
    EXPECT_GT(fs::file_size(args.back()), 1000u) << args.back();
  }
  EXPECT_EQ(rotavg::render::read_png(out("residual.png")).width, 1600);
  EXPECT_EQ(rotavg::render::read_png(out("angle.png")).height, 1000);  // the default size
  const std::string pdf = slurp(out("axis.pdf"));
  EXPECT_NE(pdf.find("(sample index) Tj"), std::string::npos);
  EXPECT_NE(pdf.find("(angle about (0, -1, 0) (\\241)) Tj"), std::string::npos)
      << "the axis, normalised, and the degree sign in the PDF's MacRoman";
}

TEST_F(PlotCli, SvgHasTheYTitleOfEachKind) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"angle", "rotation angle (°)"},
      {"residual:eu-pd", "distance to the eu-pd average (°)"},
  };
  for (const auto& [y, title] : cases) {
    const auto r = run_rotavg({"plot", ROTAVG_PENDULUM, "--y", y, "-o", out("p.svg")});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    EXPECT_NE(slurp(out("p.svg")).find(">" + title + "<"), std::string::npos) << y;
  }
}

TEST_F(PlotCli, BadOptionsExit2AndWriteNothing) {
  expect_usage_error({"--y", "speed"}, "--y speed: unknown value (expected angle");
  expect_usage_error({"--y", "residual:nope"}, "--y residual:nope: unknown method 'nope'");
  expect_usage_error({"--y", "angle-about:xyz"}, "unknown method 'xyz' (known: ");
  expect_usage_error({"--y", "angle-about:1,2"}, "the axis must be three numbers");
  expect_usage_error({"--y", "angle-about:0,0,0"}, "the axis must not be zero");
  expect_usage_error({"--x", "frame"}, "--x frame: unknown value (expected time or index)");
  expect_usage_error({"--size", "10x10"}, "--size 10x10");
  expect_usage_error({"--size", "big"}, "--size big");
}

TEST_F(PlotCli, BadInputExits2) {
  const std::string bad = out("bad.csv");
  std::ofstream(bad) << "qw,qx,qy,qz\n1,0,0\n";
  const auto r = run_rotavg({"plot", bad, "-o", out("p.png")});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_FALSE(fs::exists(out("p.png")));
  const auto missing = run_rotavg({"plot", out("none.csv"), "-o", out("p.png")});
  EXPECT_EQ(missing.exit_code, 2) << missing.err;
}

TEST_F(PlotCli, IsListedInRotavgsHelp) {
  const auto r = run_rotavg({"--help"});
  EXPECT_NE(r.out.find("plot"), std::string::npos) << r.out;
  const auto help = run_rotavg({"plot", "--help"});
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("angle-about:ri-rv"), std::string::npos) << help.out;
}

}  // namespace
