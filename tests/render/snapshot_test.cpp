// Every snapshot scene, rendered through OSMesa, against its baseline.
#include "rotavg/render/snapshot.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "snapshot_cases.hpp"
#include "snapshot_check.hpp"

namespace rotavg::render::testing {
namespace {

class Snapshot : public ::testing::TestWithParam<std::string> {};

TEST_P(Snapshot, MatchesBaseline) {
  const SnapshotCase& c = snapshot_case(GetParam());
  Scene scene;
  c.setup(scene);
  const Image image = render_image(scene, kSnapshotWidth, kSnapshotHeight);
  EXPECT_TRUE(matches_baseline(c.name, image, ROTAVG_BASELINE_DIR, ROTAVG_SNAPSHOT_OUTPUT_DIR));
}

// The Mesa the baselines were rendered with (tools/refresh-baselines.sh writes it).
std::string baseline_mesa() {
  std::ifstream in(std::string(ROTAVG_BASELINE_DIR) + "/MESA_VERSION");
  std::string version;
  std::getline(in, version);
  return version;
}

// llvmpipe draws the same pixels every time: with the Mesa the baselines were
// made with, not one pixel may differ (issue 14). The tolerant check above is
// for other Mesa versions.
TEST_P(Snapshot, IsPixelIdenticalToItsBaselineWithTheSameMesa) {
  const std::string mesa = ROTAVG_MESA_VERSION;
  if (mesa.empty() || mesa != baseline_mesa())
    GTEST_SKIP() << "baselines made with Mesa '" << baseline_mesa() << "', this is '" << mesa
                 << "': only the tolerant comparison applies";
  const SnapshotCase& c = snapshot_case(GetParam());
  Scene scene;
  c.setup(scene);
  const Image image = render_image(scene, kSnapshotWidth, kSnapshotHeight);
  CompareOptions exact;
  exact.threshold = 0;
  exact.radius = 0;
  exact.max_differing = 0;
  EXPECT_TRUE(matches_baseline(c.name, image, ROTAVG_BASELINE_DIR,
                               std::string(ROTAVG_SNAPSHOT_OUTPUT_DIR) + "-exact", exact));
}

std::vector<std::string> names() {
  std::vector<std::string> n;
  for (const auto& c : snapshot_cases()) n.push_back(c.name);
  return n;
}

INSTANTIATE_TEST_SUITE_P(Baselines, Snapshot, ::testing::ValuesIn(names()), [](const auto& info) {
  std::string s = info.param;
  for (auto& ch : s)
    if (ch == '-') ch = '_';
  return s;
});

}  // namespace
}  // namespace rotavg::render::testing
