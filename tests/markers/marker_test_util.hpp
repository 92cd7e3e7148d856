// Helpers of the marker tests: small trajectories, temp files, the error of a read.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>

#include "rotavg/core/io/read_rotations.hpp"
#include "rotavg/core/markers.hpp"
#include "test_support/temp_dir.hpp"

namespace markertest {

using rotavg::MarkerTrajectories;
using rotavg::Quat;
using rotavg::Vec3;

// `frames` frames of a rigid 4-marker cluster turning about `axis` by 0.01 rad
// per frame, in mm, with the given marker missing every 7th frame (-1: none).
inline MarkerTrajectories turning_cluster(std::size_t frames, const Vec3& axis, int gap = -1) {
  MarkerTrajectories m;
  m.labels = {"A", "B", "C", "D"};
  m.frames = frames;
  m.rate_hz = 100.0;
  const Vec3 shape[4] = {{50, 0, 0}, {0, 40, 0}, {0, 0, 30}, {-20, -20, 10}};
  for (std::size_t f = 0; f < frames; ++f) {
    const Quat r(Eigen::AngleAxisd(0.01 * static_cast<double>(f), axis.normalized()));
    for (int k = 0; k < 4; ++k) {
      const bool seen = !(k == gap && f % 7 == 3);
      m.positions.push_back(seen ? Vec3(r * shape[k] + Vec3(100, 200, 300)) : Vec3(Vec3::Zero()));
      m.visible.push_back(seen ? 1 : 0);
    }
    m.time.push_back(static_cast<double>(f) / m.rate_hz);
  }
  return m;
}

inline std::filesystem::path temp_file(const std::string& name, const std::string& bytes) {
  // One folder per process: ctest runs each test case as its own process, two at a time.
  static const rotavg::test_support::TempDir dir("marker-tests");
  return dir.write(name, bytes);
}

// The message of reading `bytes` as file `name` (fails when it reads).
inline std::string read_error(const std::string& name, const std::string& bytes,
                              const rotavg::io::ReadOptions& options = {}) {
  const std::filesystem::path p = temp_file(name, bytes);
  try {
    rotavg::io::read_rotations(p.string(), options);
  } catch (const rotavg::io::InputError& e) {
    EXPECT_EQ(e.file, p.string());
    return e.what();
  }
  ADD_FAILURE() << name << " was read";
  return "";
}

inline double angle_between(const Quat& a, const Quat& b) {
  const Quat d = a.conjugate() * b;
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

}  // namespace markertest
