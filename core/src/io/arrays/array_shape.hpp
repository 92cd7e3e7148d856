// What the shape of a numeric array means: which axis counts the rotations,
// where each component of a rotation is (for C and Fortran order), and the
// format the shape and the options give.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "io/read_input.hpp"
#include "io/text/read_diagnostics.hpp"
#include "rotavg/core/io/read_rotations.hpp"
#include "rotavg/core/io/rotation_format.hpp"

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

// Where sample s's component c (canonical order) is, in elements from element 0:
// s * sample_stride + component_offset[c].
struct Addressing {
  std::size_t samples = 0;
  bool sample_axis_first = true;
  std::size_t sample_stride = 1;
  std::vector<std::size_t> component_offset;
  std::vector<std::vector<std::size_t>> component_index;  // the other axes' indices
};

// The addressing of a vector (one component per sample).
Addressing vector_addressing(const ArrayInfo& a);

// "[5, 1, 2]": the array index of sample `sample`'s component `component`
// (canonical order); the whole rotation (component < 0) is "[5, :, :]".
std::string index_text(const Addressing& ad, std::size_t sample, int component);

struct Interpretation {
  RotationFormat format;
  Addressing addressing;
};
// The format and addressing of `a` for `options` (format): InputError for a
// shape that holds no rotations or does not fit the format, FormatNeeded for
// Nx4 without a format; warnings for the ambiguous 3x3x3 and 3x3.
Interpretation interpret_shape(const ArrayInfo& a, const std::string& file,
                               const ReadOptions& options, Warnings& warnings);

}  // namespace rotavg::io::detail
