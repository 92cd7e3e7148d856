// `rotavg render --help` lists every display option's flag (from the table in
// render/display_options.hpp) with its help text.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
#include <string>

#include "rotavg/render/display_options.hpp"

namespace {

std::string help_text(int& code) {
  FILE* pipe = popen((std::string(ROTAVG_EXE) + " render --help 2>&1").c_str(), "r");
  std::string out;
  char buf[4096];
  while (std::size_t n = fread(buf, 1, sizeof buf, pipe)) out.append(buf, n);
  const int status = pclose(pipe);
  code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return out;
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
