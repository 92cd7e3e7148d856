// NumPy files: one .npy array, or an .npz archive of them (savez, stored, or
// savez_compressed, deflated), read as a data set (array_rotations.hpp).
#pragma once

#include <string>
#include <string_view>

#include "io/arrays/array_choice.hpp"
#include "io/read_input.hpp"
#include "io/read_monitor.hpp"
#include "rotavg/core/io/read_rotations.hpp"

namespace rotavg::io::detail {

// Throw InputError naming `file`.
ReadResult read_npy(const Input& input, const std::string& file, const ReadOptions& options,
                    Monitor* monitor);
ReadResult read_npz(const Input& input, const std::string& file, const ReadOptions& options,
                    Monitor* monitor);

// The arrays of an .npz, and the one of a .npy (named "array"), for io::list_arrays.
std::vector<ArrayEntry> npz_entries(const Input& input, const std::string& file);
ArrayEntry npy_entry(const Input& input, const std::string& file);

}  // namespace rotavg::io::detail
