// NumPy arrays in and out: the caller's buffer handed to the core's reader as
// it is (io::MemoryArray: float64 or float32, C or Fortran order, no copy),
// and a data set back as arrays.
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <string>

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

// InputError for an array without rotations (shape (0, 4)).
void check_not_empty(const io::ReadResult& input, const pybind11::array& rotations);

// (rotations (N, 4) quat_wxyz, weights (N,) or None, times (N,) or None, labels list or None).
pybind11::tuple sample_arrays(const io::ReadResult& input);

}  // namespace rotavg::python
