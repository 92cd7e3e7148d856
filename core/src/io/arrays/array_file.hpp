// A file of named arrays (MAT-file, .npz) read as a data set: the rotations,
// weights and labels chosen (array_choice.hpp), each read and checked
// (array_rotations.hpp).
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "io/arrays/array_choice.hpp"
#include "io/arrays/array_rotations.hpp"
#include "io/read_monitor.hpp"

namespace rotavg::io::detail {

// One array's values and what keeps them alive.
struct OpenedArray {
  ArrayInfo info;
  std::shared_ptr<void> keep;
};

class ArrayFile {
 public:
  virtual ~ArrayFile() = default;
  virtual const std::vector<ArrayEntry>& entries() const = 0;
  // Reads entry `i` (one that has no refusal). Throws InputError.
  virtual OpenedArray open(std::size_t i) const = 0;
};

// `container` starts ReadResult::format ("mat", "npz"); `kind` is "variable"
// or "entry".
ReadResult read_array_file(const ArrayFile& arrays, const std::string& file,
                           const std::string& container, const std::string& kind,
                           const ReadOptions& options, Monitor* monitor);

}  // namespace rotavg::io::detail
