// `rotavg average ARGS... --json`, parsed; a non-zero exit is a test failure
// (and an empty document).
#pragma once

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run_rotavg.hpp"

namespace rotavg::cli_test {

inline nlohmann::json average_json(std::vector<std::string> args) {
  args.insert(args.begin(), "average");
  args.push_back("--json");
  const RunResult r = run_rotavg(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return r.exit_code == 0 ? nlohmann::json::parse(r.out) : nlohmann::json();
}

}  // namespace rotavg::cli_test
