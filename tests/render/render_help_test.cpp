// `rotavg render --help` lists every display option's flag (from the table in
// render/display_options.hpp) with its help text.
#include <gtest/gtest.h>

#include <string>

#include "rotavg/render/display_options.hpp"
#include "test_support/run_program.hpp"

namespace {

std::string help_text(int& code) {
  const rotavg::test_support::RunResult r = rotavg::test_support::run_program(
      ROTAVG_EXE, {"render", "--help"},
      rotavg::test_support::RunOptions().merge_stderr().through_pipes());
  code = r.exit_code;
  return r.out;
}

TEST(RenderHelp, ListsEveryDisplayOptionsFlag) {
  int code = -1;
  const std::string help = help_text(code);
  ASSERT_EQ(code, 0) << help;
  int flags = 0;
  for (const auto& d : rotavg::render::display_options()) {
    if (d.cli.empty()) continue;  // set through another flag (residual_method: --color-by)
    ++flags;
    EXPECT_NE(help.find(d.cli), std::string::npos) << d.key << "\n" << help;
    EXPECT_NE(help.find(d.cli_help()), std::string::npos) << d.key << "\n" << help;
  }
  EXPECT_GE(flags, 8);
  // The flags that are not display options are still there.
  for (const char* flag :
       {"--size", "--camera", "--view", "--format", "--output", "--methods", "--title", "--backend",
        "--no-ball", "--reference", "--threshold", "--radius", "--max-differing"})
    EXPECT_NE(help.find(flag), std::string::npos) << flag;
}

}  // namespace
