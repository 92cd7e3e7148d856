// Shared helpers of the reader tests: reference rotations built with Eigen's
// own conversions (independent of rotavg's), text writers, temp files.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "rotavg/core/io/read_rotations.hpp"
#include "test_support/read_file.hpp"
#include "test_support/temp_dir.hpp"

namespace iotest {

using Quat = Eigen::Quaterniond;

inline std::vector<Quat> random_rotations(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g;
  std::vector<Quat> out;
  for (int i = 0; i < n; ++i) out.push_back(Quat(g(rng), g(rng), g(rng), g(rng)).normalized());
  return out;
}

// Angle between two rotations, from the vector part of a^-1 b (exact near 0).
inline double angle_between(const Quat& a, const Quat& b) {
  const Quat d = a.normalized().conjugate() * b.normalized();
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

inline std::string num(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}

inline std::string join(const std::vector<double>& v, const std::string& sep = ",") {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? sep : "") + num(v[i]);
  return s;
}

inline rotavg::io::ReadResult parse(const std::string& text, const std::string& format = "auto") {
  rotavg::io::ReadOptions o;
  o.format = format;
  return rotavg::io::parse_rotations(text, "t.csv", o);
}

inline rotavg::io::ReadResult parse(const std::string& text, const rotavg::io::ReadOptions& o) {
  return rotavg::io::parse_rotations(text, "t.csv", o);
}

// Parses and returns the InputError (fails the test if there is none).
inline rotavg::io::InputError error_of(const std::string& text,
                                       const rotavg::io::ReadOptions& o = {}) {
  try {
    rotavg::io::parse_rotations(text, "t.csv", o);
  } catch (const rotavg::io::InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for:\n" << text.substr(0, 200);
  return rotavg::io::InputError("", 0, 0, "");
}

inline rotavg::io::InputError error_of(const std::string& text, const std::string& format) {
  rotavg::io::ReadOptions o;
  o.format = format;
  return error_of(text, o);
}

using rotavg::test_support::read_file;
using rotavg::test_support::TempDir;  // dir.path(NAME), dir.write(NAME, BYTES)

}  // namespace iotest
