// Rotations already in memory (a NumPy array handed over by the Python
// module), read by the reader of .npy arrays (array_rotations.hpp): the same
// shapes, formats, checks and messages, straight from the caller's memory.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "rotavg/core/io/read_rotations.hpp"

namespace rotavg::io {

// A dense array of float64 (item_size 8) or float32 (4) in this machine's byte
// order, C order or (fortran_order) first index fastest. Not copied: it must
// stay alive and unchanged during the call.
struct MemoryArray {
  const void* data = nullptr;
  std::vector<std::size_t> shape;
  std::size_t item_size = 8;
  bool fortran_order = false;
};

// The rotations of `rotations` with `options` (format, degrees, orthonormalize;
// the other options name columns or arrays of files and must be unset), as a
// .npy of that shape. `name` stands for the file in messages and is the
// result's path; format is "array <format>". Throws InputError (and
// FormatNeeded for Nx4 with format auto), Cancelled through `control`.
ReadResult read_memory_rotations(const MemoryArray& rotations, const std::string& name,
                                 const ReadOptions& options, const ReadControl& control = {});

// A vector of `samples` weights (shape N, Nx1 or 1xN): finite, non-negative,
// not all zero; InputError naming `name` otherwise.
std::vector<double> read_memory_weights(const MemoryArray& weights, std::size_t samples,
                                        const std::string& name);

}  // namespace rotavg::io
