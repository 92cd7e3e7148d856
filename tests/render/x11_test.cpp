// The x11 backend (under xvfb-run): it renders, and agrees with the OSMesa
// path within the snapshot comparison (wide lines may differ slightly).
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "rotavg/render/image_compare.hpp"
#include "rotavg/render/snapshot.hpp"
#include "snapshot_cases.hpp"
#include "snapshot_check.hpp"
#include "test_support/run_program.hpp"

namespace rotavg::render::testing {
namespace {

TEST(X11, DisplayIsSet) {
  const char* display = std::getenv("DISPLAY");
  ASSERT_TRUE(display && *display) << "run under xvfb-run: the x11 tests need a display";
}

TEST(X11, MatchesTheOsmesaBaselines) {
  for (const char* name : {"case3-all-methods", "case2-residual", "view-plus-z"}) {
    Scene scene;
    snapshot_case(name).setup(scene);
    const Image x11 = render_image(scene, kSnapshotWidth, kSnapshotHeight, Backend::x11);
    CompareOptions cross_path;  // wide lines are rasterized differently by the two paths
    cross_path.max_differing = 400;
    EXPECT_TRUE(
        matches_baseline(name, x11, ROTAVG_BASELINE_DIR, ROTAVG_SNAPSHOT_OUTPUT_DIR, cross_path));
  }
}

#ifdef ROTAVG_EXE
TEST(X11, CommandLineBackend) {
  namespace fs = std::filesystem;
  const std::string dir = std::string(ROTAVG_SNAPSHOT_OUTPUT_DIR) + "/cli";
  fs::create_directories(dir);
  const std::string data = dir + "/one.csv";
  std::FILE* f = std::fopen(data.c_str(), "w");
  std::fputs("rx,ry,rz\n0.3,0.2,0.1\n0.35,0.2,0.1\n", f);
  std::fclose(f);
  const std::string out = dir + "/x11.png";
  fs::remove(out);
  const std::vector<std::string> args{"render",    data,  "-o",     out,
                                      "--backend", "x11", "--size", "300x200"};
  const test_support::RunResult r = test_support::run_program(ROTAVG_EXE, args);
  ASSERT_EQ(r.exit_code, 0) << "rotavg render " << data << " -o " << out << "\n" << r.err;
  const Image im = read_png(out);
  EXPECT_EQ(im.width, 300);
  EXPECT_EQ(im.height, 200);
}
#endif

}  // namespace
}  // namespace rotavg::render::testing
