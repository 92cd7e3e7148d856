// MATLAB MAT-files, version 5 and 7.3 (HDF5), through libmatio: a variable of
// rotations (array_rotations.hpp) chosen as array_choice.hpp says.
#pragma once

#include <string>
#include <string_view>

#include "io/arrays/array_choice.hpp"
#include "io/read_monitor.hpp"
#include "rotavg/core/io/read_rotations.hpp"

namespace rotavg::io::detail {

// Throws InputError naming `file`.
ReadResult read_mat(const std::string& path, const std::string& file, const ReadOptions& options,
                    Monitor* monitor);

// The variables of the MAT-file at `path`, for io::list_arrays.
std::vector<ArrayEntry> mat_entries(const std::string& path, const std::string& file);

}  // namespace rotavg::io::detail
