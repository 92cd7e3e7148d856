// The bundled data sets in resources/datasets are what the generators make at
// the defaults tools/regenerate-datasets.sh uses (guards against stale files).
#include <gtest/gtest.h>

#include <fstream>
#include <string>

#include "rotavg/core/generators.hpp"
#include "rotavg/core/io/read_rotations.hpp"

namespace rotavg {
namespace {

void expect_bundled(const char* name, const RotationSet& want, const char* format) {
  const io::ReadResult r = io::read_rotations(std::string(ROTAVG_DATASETS) + "/" + name);
  EXPECT_EQ(r.format, format) << name;
  ASSERT_EQ(r.set.size(), want.size()) << name << ": run tools/regenerate-datasets.sh";
  for (std::size_t i = 0; i < want.size(); ++i) {
    const Quat& a = r.set.rotations[i];
    const Quat& b = want.rotations[i];
    EXPECT_LE(std::min((a.coeffs() - b.coeffs()).norm(), (a.coeffs() + b.coeffs()).norm()), 1e-12)
        << name << " row " << i;
  }
  EXPECT_EQ(r.set.labels, want.labels) << name;
  if (want.times.empty()) return;
  if (!r.set.times.empty()) {  // a reader that parses the time column
    EXPECT_EQ(r.set.times, want.times) << name;
    return;
  }
  // A reader that does not parse it yet: the column is there, with the times.
  std::ifstream in(std::string(ROTAVG_DATASETS) + "/" + name);
  std::string line;
  while (std::getline(in, line) && line.rfind('#', 0) == 0) {
  }
  EXPECT_EQ(line, "qw,qx,qy,qz,time,label") << name;
  for (std::size_t i = 0; i < want.size() && std::getline(in, line); ++i) {
    const std::size_t label = line.rfind(','), time = line.rfind(',', label - 1);
    ASSERT_NE(time, std::string::npos) << name << " row " << i;
    EXPECT_EQ(std::stod(line.substr(time + 1, label - time - 1)), want.times[i])
        << name << " row " << i;
  }
}

TEST(BundledDatasets, MatchTheGenerators) {
  expect_bundled("case1.csv", generate_case1(), "quat-wxyz");
  expect_bundled("case2.csv", generate_case2(), "quat-wxyz");
  expect_bundled("case3.csv", generate_case3(), "quat-wxyz");
  expect_bundled("pendulum.csv", generate_pendulum(), "quat-wxyz");
  expect_bundled("pendulum-full.csv", generate_pendulum(pendulum_full_options()), "quat-wxyz");
}

// The bundled capture holds what generate_pendulum_markers makes: the same
// rotations come out of it as out of the generator's trajectories fitted.
TEST(BundledDatasets, MarkerCaptureMatchesTheGenerator) {
  const MarkerFit want = fit_markers(generate_pendulum_markers());
  for (const char* name : {"pendulum-markers.c3d", "pendulum-markers.trc"}) {
    const io::ReadResult r = io::read_rotations(std::string(ROTAVG_DATASETS) + "/" + name);
    ASSERT_TRUE(r.markers) << name;
    ASSERT_EQ(r.set.size(), want.set.size()) << name << ": run tools/regenerate-datasets.sh";
    EXPECT_EQ(r.markers->markers, (std::vector<std::string>{"M1", "M2", "M3", "M4", "M5"}));
    for (std::size_t i = 0; i < want.set.size(); ++i) {
      const Quat d = r.set.rotations[i].conjugate() * want.set.rotations[i];
      ASSERT_LT(d.vec().norm(), 1e-5) << name << " frame " << i;  // float / 6-decimal files
    }
  }
}

}  // namespace
}  // namespace rotavg
