// The JSON document of `rotavg average --json`, shared by the CLI and the GUI's
// Export Results so both write the same thing.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "rotavg/core/io/read_rotations.hpp"
#include "rotavg/core/methods.hpp"

namespace rotavg {

struct InputSummary {
  std::string path;
  std::string format;
  std::size_t count = 0;
  bool weighted = false;
  std::string weights_column;  // the column the weights came from; empty: unweighted
};
// The summary of what was read (path, format, count, weights).
InputSummary input_summary(const io::ReadResult& input);

// {"input": {...}, "methods": [{"id", "status", "message", "warnings", "angle_rad", "axis",
// "rotvec", "quat_wxyz", "matrix", "iterations", "time_ms", "residual_deg"}]}.
// A failed method has null rotation fields: no number is dressed as a result.
nlohmann::json results_to_json(const InputSummary& input, const std::vector<MethodResult>& results);
nlohmann::json method_result_to_json(const MethodResult& result);

}  // namespace rotavg
