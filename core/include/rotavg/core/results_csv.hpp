// The results as a CSV table (one row per method), and Export Results' file
// writer: that table or the JSON of `rotavg average --json` (results_json.hpp).
#pragma once

#include <string>
#include <vector>

#include "rotavg/core/io/read_rotations.hpp"
#include "rotavg/core/methods.hpp"
#include "rotavg/core/results_json.hpp"

namespace rotavg {

// Header id,status,message,angle_rad,angle_deg,axis_x..z,rotvec_x..z,quat_w..z,
// iterations,time_ms,residual_{rms,median,max}_deg; numbers in %.17g, the
// quaternion canonical (w >= 0). A failed method leaves its rotation and
// residual fields empty (no number dressed as a result, as in the JSON).
std::string results_csv_text(const std::vector<MethodResult>& results);

// By the file name's extension: ".csv" (any case) writes results_csv_text,
// anything else the JSON of `rotavg average --json` for `input`. Written
// through io::write_output_file (atomic for a file, through a link, in place
// for a FIFO or character device). Throws io::OutputError (a
// std::runtime_error) naming the path on failure.
void write_results_file(const std::string& path, const io::ReadResult& input,
                        const std::vector<MethodResult>& results);
// The same with the input as summarised (a subset: its `selected` and `selection`), and
// the JSON's "dispersion" and "outliers" (flags of the input's rows) when given, as
// `rotavg average --json` writes them.
void write_results_file(const std::string& path, const InputSummary& input,
                        const std::vector<MethodResult>& results,
                        const SetDispersion* dispersion = nullptr,
                        const std::optional<OutlierFlags>* outliers = nullptr);

}  // namespace rotavg
