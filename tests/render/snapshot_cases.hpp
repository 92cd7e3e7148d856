// The scenes of the snapshot tests, shared by the OSMesa and x11 tests and
// by tools/refresh-baselines.sh (through the snapshot test binary).
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "rotavg/render/scene.hpp"

namespace rotavg::render::testing {

inline constexpr int kSnapshotWidth = 640;
inline constexpr int kSnapshotHeight = 480;

struct SnapshotCase {
  std::string name;  // baseline file tests/baselines/<name>.png
  std::function<void(Scene&)> setup;
};

const std::vector<SnapshotCase>& snapshot_cases();
const SnapshotCase& snapshot_case(const std::string& name);

}  // namespace rotavg::render::testing
