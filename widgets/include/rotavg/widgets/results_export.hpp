// Export Results: the JSON of `rotavg average --json` (rotavg::results_to_json)
// or a CSV table with one row per method.
#pragma once

#include <string>
#include <vector>

#include "rotavg/core/io/read_rotations.hpp"
#include "rotavg/core/methods.hpp"

namespace rotavg::widgets {

std::string results_json_text(const io::ReadResult& input,
                              const std::vector<MethodResult>& results);
std::string results_csv_text(const std::vector<MethodResult>& results);
// By extension: ".csv" writes CSV, anything else JSON. Written through
// io::write_output_file (atomic for a file, through a link, in place for a
// FIFO or character device). Throws io::OutputError (a std::runtime_error)
// naming the path on failure.
void write_results_file(const std::string& path, const io::ReadResult& input,
                        const std::vector<MethodResult>& results);

}  // namespace rotavg::widgets
