// The text table reader: the layout from the first lines, then the data rows,
// in two halves on two threads for large inputs, straight into the result's
// arrays.
#pragma once

#include <string>

#include "io/read_input.hpp"
#include "io/read_monitor.hpp"
#include "rotavg/core/io/read_rotations.hpp"

namespace rotavg::io::detail {

// Reads `input` as CSV, TSV or whitespace-separated text; `name` stands for
// it in messages. Throws InputError, ReadCancelled through `monitor`.
ReadResult read_table(const Input& input, const std::string& name, const ReadOptions& options,
                      Monitor* monitor);

}  // namespace rotavg::io::detail
