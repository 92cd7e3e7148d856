// Every snapshot scene, rendered through OSMesa, against its baseline.
#include "rotavg/render/snapshot.hpp"

#include <gtest/gtest.h>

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
