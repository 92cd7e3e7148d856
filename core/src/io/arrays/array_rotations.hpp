// Rotations held in a numeric array (a NumPy .npy/.npz entry or a MAT-file
// variable): what its shape means, and its elements read in blocks and
// checked by the same rules as the rows of a text file (read_convert.hpp).
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "io/arrays/array_shape.hpp"
#include "io/read_monitor.hpp"
#include "io/text/read_diagnostics.hpp"
#include "rotavg/core/io/read_rotations.hpp"

namespace rotavg::io::detail {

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
// A vector of N finite numbers: the times, in seconds (or frame numbers).
std::vector<double> read_array_times(const ArrayInfo& array, std::size_t samples,
                                     const std::string& file);
// A vector of N numbers (times) as labels.
std::vector<std::string> read_array_labels(const ArrayInfo& array, std::size_t samples,
                                           const std::string& file);

}  // namespace rotavg::io::detail
