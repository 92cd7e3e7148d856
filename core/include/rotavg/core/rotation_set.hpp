// A data set of rotations: the samples to average plus optional weights and
// labels, as loaded from a file or made by a generator.
#pragma once

#include <string>
#include <vector>

#include "rotavg/core/rotation.hpp"

namespace rotavg {

struct RotationSet {
  std::vector<Quat> rotations;      // unit quaternions
  std::vector<double> weights;      // empty: all weights 1
  std::vector<std::string> labels;  // empty, or one label/time per rotation
  // Empty, or one numeric time per rotation in seconds (a `time`/`t` column,
  // or a marker capture's frame times); consumers fall back to the index.
  std::vector<double> times;

  std::size_t size() const { return rotations.size(); }
  bool weighted() const { return !weights.empty(); }
  double weight(std::size_t i) const { return weights.empty() ? 1.0 : weights[i]; }
  double time(std::size_t i) const { return times.empty() ? double(i) : times[i]; }
};

}  // namespace rotavg
