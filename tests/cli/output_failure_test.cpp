// A result that cannot be written is not a success: with stdout on a full disk (/dev/full),
// a script must see a non-zero exit code and a message, never exit 0 with the answer lost.
#include <gtest/gtest.h>

#include "run_rotavg.hpp"

namespace rotavg::cli_test {
namespace {

void expect_write_failure_reported(const std::vector<std::string>& args) {
  const RunResult r = run_rotavg(args, "", "/dev/full");
  EXPECT_EQ(r.signal, 0);
  EXPECT_NE(r.exit_code, 0) << "the output was lost but the exit code says done";
  EXPECT_FALSE(r.err.empty());
}

TEST(CliOutputFailure, AverageTable) {
  expect_write_failure_reported({"average", dataset("case1.csv")});
}

TEST(CliOutputFailure, AverageJson) {
  expect_write_failure_reported({"average", dataset("case1.csv"), "--json"});
}

TEST(CliOutputFailure, GenerateToStdout) { expect_write_failure_reported({"generate", "case1"}); }

}  // namespace
}  // namespace rotavg::cli_test
