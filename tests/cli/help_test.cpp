// `rotavg --help`, `COMMAND --help`, `--version` and bad subcommands, as a user meets them.
#include <gtest/gtest.h>

#include "run_rotavg.hpp"

namespace rotavg::cli_test {
namespace {

const char* const kMethodIds[] = {"eu-svd", "eu-pd", "ri-m",  "ri-rv",
                                  "qaa",    "rva",   "ri-l1", "ri-trim"};
const char* const kFormats[] = {"matrix", "quat-wxyz",  "quat-xyzw",
                                "rotvec", "axis-angle", "euler-"};

TEST(CliHelp, TopLevelHelpNamesBothCommandsAndExitCodes) {
  const RunResult r = run_rotavg({"--help"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("average"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("generate"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Exit codes"), std::string::npos) << r.out;
}

TEST(CliHelp, VersionPrintsTheProjectVersion) {
  const RunResult r = run_rotavg({"--version"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find(ROTAVG_EXPECTED_VERSION), std::string::npos) << r.out;
}

TEST(CliHelp, AverageHelpNamesEveryMethodAndFormat) {
  const RunResult r = run_rotavg({"average", "--help"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* id : kMethodIds) EXPECT_NE(r.out.find(id), std::string::npos) << id;
  for (const char* f : kFormats) EXPECT_NE(r.out.find(f), std::string::npos) << f;
  for (const char* opt : {"--methods", "--json", "--weights", "--format"})
    EXPECT_NE(r.out.find(opt), std::string::npos) << opt;
}

TEST(CliHelp, GenerateHelpNamesEveryCase) {
  const RunResult r = run_rotavg({"generate", "--help"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  for (const char* c : {"case1", "case2", "case3", "pendulum"})
    EXPECT_NE(r.out.find(c), std::string::npos) << c;
}

TEST(CliHelp, GenerateCaseHelpNamesEveryOutputFormat) {
  for (const char* c : {"case1", "case2", "case3", "pendulum"}) {
    const RunResult r = run_rotavg({"generate", c, "--help"});
    EXPECT_EQ(r.exit_code, 0) << c << ": " << r.err;
    for (const char* f : kFormats) EXPECT_NE(r.out.find(f), std::string::npos) << c << " " << f;
  }
}

TEST(CliHelp, NoCommandIsAUsageError) {
  const RunResult r = run_rotavg({});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_FALSE(r.err.empty());
}

// A typo such as `rotavg averge` must say which word was not understood.
TEST(CliHelp, UnknownCommandIsNamed) {
  const RunResult r = run_rotavg({"averge", "x.csv"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find("averge"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace rotavg::cli_test
