// `rotavg generate` end to end: the built binary writes the library's data sets,
// and bad options exit with code 2 leaving no file behind.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

#include "rotavg/core/angles.hpp"
#include "rotavg/core/generators.hpp"
#include "rotavg/core/io/read_rotations.hpp"
#include "test_support/run_program.hpp"
#include "test_support/temp_dir.hpp"

namespace rotavg {
namespace {

namespace fs = std::filesystem;

class GenerateCli : public ::testing::Test {
 protected:
  // Exit code of `rotavg ARGS`, stdout to out.txt and stderr to err.txt in the directory.
  int run(const std::string& args) const {
    const std::string cmd = std::string("'") + ROTAVG_EXE + "' " + args + " >'" +
                            (dir_ / "out.txt").string() + "' 2>'" + (dir_ / "err.txt").string() +
                            "'";
    return test_support::run_shell(cmd).exit_code;
  }
  std::string file(const char* name) const { return (dir_ / name).string(); }

  test_support::TempDir tmp_{"cli-generate"};
  const fs::path dir_ = tmp_.path();
};

void expect_same(const RotationSet& got, const RotationSet& want, double tol) {
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t i = 0; i < got.size(); ++i) {
    const double d = std::min((got.rotations[i].coeffs() - want.rotations[i].coeffs()).norm(),
                              (got.rotations[i].coeffs() + want.rotations[i].coeffs()).norm());
    EXPECT_LE(d, tol) << i;
  }
  EXPECT_EQ(got.labels, want.labels);
}

TEST_F(GenerateCli, WritesTheLibrarysSets) {
  ASSERT_EQ(run("generate case1 -o '" + file("c1.csv") + "'"), 0);
  expect_same(io::read_rotations(file("c1.csv")).set, generate_case1(), 1e-15);

  ASSERT_EQ(run("generate case1 -n 7 --theta 2*pi/3 --alpha 0.5 --format matrix -o '" +
                file("c1m.csv") + "'"),
            0);
  const io::ReadResult m = io::read_rotations(file("c1m.csv"));
  EXPECT_EQ(m.format, "matrix");
  expect_same(m.set, generate_case1(7, 2 * kPi / 3, 0.5), 1e-14);

  ASSERT_EQ(run("generate case2 --seed 5 -n 30 --mean 0.1,-0.2,pi/4 -o '" + file("c2.csv") + "'"),
            0);
  Case2Options c2;  // sigma: the default, the same in the CLI and the library
  c2.count = 30;
  c2.mean_rotvec = Vec3(0.1, -0.2, kPi / 4);
  c2.seed = 5;
  expect_same(io::read_rotations(file("c2.csv")).set, generate_case2(c2), 1e-15);
  ASSERT_EQ(run("generate case2 -o '" + file("c2d.csv") + "'"), 0);
  expect_same(io::read_rotations(file("c2d.csv")).set, generate_case2(), 1e-15);

  ASSERT_EQ(run("generate case3 --format rotvec"), 0);  // to standard output
  expect_same(io::read_rotations(file("out.txt")).set, generate_case3(), 1e-15);
}

TEST_F(GenerateCli, PendulumKeepsTimeLabels) {
  ASSERT_EQ(run("generate pendulum --frames 600 --seed 3 -o '" + file("p.csv") + "'"), 0);
  PendulumOptions o;
  o.frames = 600;
  o.seed = 3;
  const io::ReadResult r = io::read_rotations(file("p.csv"));
  EXPECT_EQ(r.format, "quat-wxyz");
  expect_same(r.set, generate_pendulum(o), 1e-15);
}

TEST_F(GenerateCli, BadUsageExitsTwoAndWritesNothing) {
  const std::string out = "-o '" + file("x.csv") + "'";
  EXPECT_EQ(run("generate case1 --theta nonsense " + out), 2);
  EXPECT_EQ(run("generate case1 --format quaternion " + out), 2);
  EXPECT_EQ(run("generate case1 -n 0 " + out), 2);
  EXPECT_EQ(run("generate case2 --sigma -1 " + out), 2);
  EXPECT_EQ(run("generate case2 --mean 1,2 " + out), 2);
  EXPECT_EQ(run("generate pendulum --rate 0 " + out), 2);
  EXPECT_EQ(run("generate case4 " + out), 2);
  EXPECT_EQ(run("generate"), 2);
  EXPECT_FALSE(fs::exists(file("x.csv")));
  EXPECT_EQ(run("generate case3 -o '" + file("missing/dir/x.csv") + "'"), 2);
  EXPECT_FALSE(fs::exists(file("missing")));
}

TEST_F(GenerateCli, HelpNamesEveryCase) {
  ASSERT_EQ(run("generate --help"), 0);
  std::FILE* f = std::fopen(file("out.txt").c_str(), "r");
  ASSERT_NE(f, nullptr);
  std::string text;
  for (int c; (c = std::fgetc(f)) != EOF;) text += static_cast<char>(c);
  std::fclose(f);
  for (const char* name : {"case1", "case2", "case3", "pendulum"})
    EXPECT_NE(text.find(name), std::string::npos) << name;
  for (const char* c : {"case1", "case2", "case3", "pendulum"})
    EXPECT_EQ(run(std::string("generate ") + c + " --help"), 0) << c;
}

}  // namespace
}  // namespace rotavg
