// NumPy arrays in and out: the caller's buffer handed to the core's reader as
// it is (io::MemoryArray: float64 or float32, C or Fortran order, no copy),
// and a data set back as arrays.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <atomic>
#include <optional>
#include <string>
#include <vector>

#include "rotavg/core/io/read_memory.hpp"

namespace rotavg::python {

// The memory of `a` (InputError naming `name` for another dtype, a byte order
// not this machine's, or a layout neither C nor Fortran contiguous; the
// Python side makes those contiguous first).
io::MemoryArray memory_array(const pybind11::array& a, const std::string& name);

// `value` as an array of floats (a list, a NumPy array of ints or floats):
// for the weights, which are few and copied.
pybind11::array float_array(const pybind11::handle& value, const std::string& name);

// Options that name columns or arrays of a file mean nothing for an array.
void check_array_read_options(const io::ReadOptions& read);

// An array of rotations and its optional weights, ready to be read without
// the GIL (the weights converted to float64 and kept alive here).
struct ArrayInput {
  io::MemoryArray rotations;
  std::optional<io::MemoryArray> weights;
  pybind11::array weights_array;
  std::size_t rows = 0;
};
ArrayInput array_input(const pybind11::array& rotations, const pybind11::object& weights);
// Reads it as average() does (no GIL needed): InputError for no rows or bad weights.
io::ReadResult read_array(const ArrayInput& in, const io::ReadOptions& read,
                          const std::atomic<bool>& cancel);

// A vector of doubles as a 1-D float64 array.
pybind11::array vector_array(const std::vector<double>& v);

// (rotations (N, 4) quat_wxyz, weights (N,) or None, times (N,) or None, labels list or None).
pybind11::tuple sample_arrays(const io::ReadResult& input);

}  // namespace rotavg::python
