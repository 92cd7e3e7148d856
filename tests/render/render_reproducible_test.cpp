// `rotavg render` of the same input writes the same bytes run after run and
// whatever the thread count (issue 14); vector figures too, once
// SOURCE_DATE_EPOCH fixes the date GL2PS stamps into them.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include "test_support/read_file.hpp"
#include "test_support/run_program.hpp"

namespace {

namespace fs = std::filesystem;

// Exit code of `env ENV rotavg render ARGS`, no display.
int render(const std::string& env, const std::string& args) {
  const std::string command = "env -u DISPLAY " + env + " " + std::string(ROTAVG_EXE) + " render " +
                              args + " >/dev/null 2>&1";
  return rotavg::test_support::run_shell(command).exit_code;
}

std::string bytes(const std::string& path) { return rotavg::test_support::read_file(path); }

class RenderReproducible : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::string(ROTAVG_TEST_TMP) + "/reproducible-" +
           ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  // Renders the pendulum sample into dir_/NAME with the given environment.
  std::string figure(const std::string& name, const std::string& env,
                     const std::string& options = "") {
    const std::string out = dir_ + "/" + name;
    EXPECT_EQ(render(env, std::string(ROTAVG_PENDULUM) + " -o " + out + " " + options), 0) << out;
    return bytes(out);
  }
  std::string dir_;
};

TEST_F(RenderReproducible, PngIsTheSameBytesRunAfterRunAndForAnyThreadCount) {
  const std::string first = figure("a.png", "OMP_NUM_THREADS=1", "--size 640x480");
  ASSERT_GT(first.size(), 1000u);
  EXPECT_EQ(figure("b.png", "OMP_NUM_THREADS=1", "--size 640x480"), first);
  EXPECT_EQ(figure("c.png", "OMP_NUM_THREADS=3", "--size 640x480"), first);
  EXPECT_EQ(figure("d.png", "OMP_NUM_THREADS=8 ROTAVG_KERNELS=baseline", "--size 640x480"), first);
}

TEST_F(RenderReproducible, VectorFiguresAreTheSameBytesWithSourceDateEpoch) {
  for (const char* ext : {"svg", "pdf", "eps"}) {
    const std::string first = figure(std::string("a.") + ext, "SOURCE_DATE_EPOCH=1700000000");
    ASSERT_GT(first.size(), 1000u) << ext;
    // Across a second boundary: GL2PS's own stamp would differ by then.
    std::this_thread::sleep_for(std::chrono::milliseconds(1100));
    EXPECT_EQ(figure(std::string("b.") + ext, "SOURCE_DATE_EPOCH=1700000000"), first) << ext;
    const std::string stamp = std::string(ext) == "pdf" ? "/CreationDate (D:20231114221320"
                                                        : "CreationDate: Tue Nov 14 22:13:20 2023";
    EXPECT_NE(first.find(stamp), std::string::npos) << ext << ": " << first.substr(0, 400);
  }
}

TEST_F(RenderReproducible, WithoutSourceDateEpochTheStampIsTheTimeOfWriting) {
  const std::string svg = figure("now.svg", "-u SOURCE_DATE_EPOCH");
  EXPECT_EQ(svg.find("CreationDate: Tue Nov 14 22:13:20 2023"), std::string::npos);
  EXPECT_NE(svg.find("CreationDate: "), std::string::npos);
}

}  // namespace
