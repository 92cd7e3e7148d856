// Rotations held in a numeric array (a NumPy .npy/.npz entry or a MAT-file
// variable): what its shape means, and its elements read in blocks and
// checked by the same rules as the rows of a text file (read_convert.hpp).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "read_diagnostics.hpp"
#include "read_input.hpp"
#include "read_monitor.hpp"
#include "rotavg/core/io/read_rotations.hpp"

namespace rotavg::io::detail {

// An n-dimensional array of float32 or float64 stored at `offset` of `bytes`.
struct ArrayInfo {
  std::vector<std::size_t> shape;
  std::size_t item_size = 8;   // 4 (float32) or 8 (float64)
  bool swap_bytes = false;     // stored in the other byte order than this machine's
  bool fortran_order = false;  // first index fastest (MATLAB's order, NumPy's order='F')
  std::size_t offset = 0;      // of element 0 in `bytes`
  const Input* bytes = nullptr;
  std::string name;          // for messages: "array", "variable 'R'", "entry 'R.npy'"
  bool matlab = false;       // 3x3x3 is then 3x3xN (MATLAB's stacking), else Nx3x3
  bool byte_offsets = true;  // messages give offsets (not for values decoded by a library)
};

// "3x3x1000", for messages.
std::string shape_text(const std::vector<std::size_t>& shape);
std::size_t element_count(const std::vector<std::size_t>& shape);  // 0 on overflow

// Whether the shape can hold rotations in any format (3x3xN, Nx3x3, NxK with
// K = 3, 4 or 9), for choosing a variable of a MAT-file or an .npz.
bool rotation_shape(const std::vector<std::size_t>& shape);

// The rotations of `array` with `options` (format, --degrees,
// --orthonormalize). `file` names the file in messages; problems are
// InputErrors naming the sample, its element and byte offset, warnings go to
// `warnings`. Sets result.format ("<container> <format>"), not path.
ReadResult read_array_rotations(const ArrayInfo& array, const std::string& file,
                                const std::string& container, const ReadOptions& options,
                                Warnings& warnings, Monitor* monitor);

// A vector of N weights (shape N, Nx1 or 1xN): finite and non-negative, not
// all zero; InputError otherwise.
std::vector<double> read_array_weights(const ArrayInfo& array, std::size_t samples,
                                       const std::string& file);
// A vector of N numbers (times) as labels.
std::vector<std::string> read_array_labels(const ArrayInfo& array, std::size_t samples,
                                           const std::string& file);

}  // namespace rotavg::io::detail
