// Which arrays of a file with several (a MAT-file's variables, an .npz's
// entries) hold the rotations, the weights and the labels: by the options
// (--variable, --weights, --label) or by the rules of the README.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "rotavg/core/io/read_rotations.hpp"

namespace rotavg::io::detail {

struct ArrayEntry {
  std::string name;  // as the user names it: the variable, the entry without ".npy"
  std::vector<std::size_t> shape;
  std::string refusal;  // why its values cannot be used (e.g. "complex"); empty: real floats
};

struct ArrayChoice {
  std::size_t rotations = 0;
  std::optional<std::size_t> weights;  // index of the weight vector
  std::optional<std::size_t> labels;   // index of the label (time) vector
  bool default_labels = false;         // labels found by name, not asked for
  std::optional<std::size_t> times;    // index of the time vector (RotationSet::times)
  bool default_times = false;          // found by name (time, t, frame), not asked for
};

// `kind` is "variable" or "entry". Rotations: options.variable, else the only
// array with a rotation shape. Weights: options.weights_column ("none": none),
// else an array named weight or weights. Labels: options.label_column, else one
// named label or time. Times: options.time_column ("none": none), else one named
// time, t or frame. Throws InputError listing the candidates.
ArrayChoice choose_arrays(const std::vector<ArrayEntry>& entries, const ReadOptions& options,
                          const std::string& file, const std::string& kind);

// "'R' (3x3x100), 'w' (100)": the arrays, for messages.
std::string list_arrays(const std::vector<ArrayEntry>& entries);

}  // namespace rotavg::io::detail
