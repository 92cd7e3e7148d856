// Issue 23: a number the user types is in range or refused. Every numeric option of
// `rotavg generate` refuses huge and non-finite values with exit code 2, a message naming
// the option and the text typed, and no output file; every --seed is a whole number in
// [0, 2^64 - 1]; counts are bounded (a usage error, never std::bad_alloc).
#include <gtest/gtest.h>

#include <filesystem>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "run_rotavg.hpp"

namespace rotavg::cli_test {
namespace {

namespace fs = std::filesystem;

struct NumericOption {
  const char* command;  // generate's case
  const char* option;
  bool vector;  // X,Y,Z
};

// Every numeric option of every case (NumericOptionsAreAllListed keeps it complete).
const std::vector<NumericOption>& numeric_options() {
  static const std::vector<NumericOption> options = [] {
    std::vector<NumericOption> o = {
        {"case1", "--count", false}, {"case1", "--theta", false},
        {"case1", "--alpha", false}, {"case2", "--count", false},
        {"case2", "--sigma", false}, {"case2", "--mean", true},
        {"case2", "--seed", false},  {"pendulum-markers", "--gaps", false}};
    for (const char* c : {"pendulum", "pendulum-full", "pendulum-markers"}) {
      for (const char* opt :
           {"--seed", "--frames", "--rate", "--amplitude", "--offset", "--frequency", "--phase",
            "--decay", "--rod-length", "--spring-amplitude", "--spring-frequency", "--noise"})
        o.push_back({c, opt, false});
      o.push_back({c, "--axis", true});
    }
    return o;
  }();
  return options;
}

// The long options `rotavg generate CASE --help` lists.
std::set<std::string> listed_options(const std::string& command) {
  const RunResult r = run_rotavg({"generate", command, "--help"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  std::set<std::string> names;
  const std::regex option(R"(^\s+(-[a-z],)?(--[a-z][a-z-]*))");  // an option's line
  std::istringstream lines(r.out);
  std::smatch m;
  for (std::string line; std::getline(lines, line);)
    if (std::regex_search(line, m, option)) names.insert(m[2]);
  return names;
}

TEST(GenerateBounds, NumericOptionsAreAllListed) {
  // The options that take no number.
  const std::set<std::string> other = {"--help", "--output", "--format", "--all-frames"};
  for (const char* command :
       {"case1", "case2", "case3", "pendulum", "pendulum-full", "pendulum-markers"}) {
    for (const std::string& name : listed_options(command)) {
      if (other.count(name)) continue;
      bool known = false;
      for (const NumericOption& o : numeric_options())
        known = known || (command == std::string(o.command) && name == o.option);
      EXPECT_TRUE(known) << "generate " << command << " " << name
                         << ": add it to numeric_options()";
    }
  }
}

TEST(GenerateBounds, EveryNumericOptionRefusesHugeAndNonFiniteValues) {
  TempDir dir;
  for (const NumericOption& o : numeric_options()) {
    for (const std::string value : {"1e300", "inf", "nan", "-1e300", "1e400"}) {
      const std::string text = o.vector ? "0.1," + value + ",0.2" : value;
      const std::string path =
          (dir.path() / (std::string(o.command) == "pendulum-markers" ? "x.c3d" : "x.csv"))
              .string();
      const RunResult r = run_rotavg({"generate", o.command, o.option, text, "-o", path});
      const std::string what = std::string("generate ") + o.command + " " + o.option + " " + text;
      EXPECT_EQ(r.exit_code, 2) << what << "\n" << r.err;
      // The option and the text typed, as the first words of the message.
      EXPECT_EQ(r.err.rfind(std::string("rotavg: ") + o.option + " " + text + ": must be ", 0), 0u)
          << what << "\n"
          << r.err;
      EXPECT_EQ(r.err.find("internal error"), std::string::npos) << what << "\n" << r.err;
      EXPECT_TRUE(r.out.empty()) << what;
      EXPECT_FALSE(fs::exists(path)) << what;
    }
  }
}

TEST(GenerateBounds, LimitsAreAcceptedAndWriteFiniteSets) {
  TempDir dir;
  const std::string path = (dir.path() / "edge.csv").string();
  for (const std::vector<std::string>& args : std::vector<std::vector<std::string>>{
           {"case1", "-n", "3", "--theta", "1e6", "--alpha", "-1e6"},
           {"case2", "-n", "3", "--sigma", "1e6", "--mean", "1e6,-1e6,1e6"},
           {"pendulum-full", "--frames", "20", "--rate", "1e-3", "--frequency", "1e6", "--decay",
            "1e12", "--amplitude", "-1e6", "--offset", "1e6", "--phase", "1e6"},
           {"pendulum-full", "--frames", "20", "--rate", "1e6", "--rod-length", "1000",
            "--spring-amplitude", "1000", "--spring-frequency", "1e6", "--noise", "1000", "--axis",
            "1e6,1e6,-1e6"},
           {"pendulum-full", "--frames", "20", "--axis", "2e-6,0,0", "--decay", "1e-300"}}) {
    std::vector<std::string> argv{"generate"};
    argv.insert(argv.end(), args.begin(), args.end());
    argv.insert(argv.end(), {"-o", path});
    const RunResult r = run_rotavg(argv);
    ASSERT_EQ(r.exit_code, 0) << args[0] << " " << args[1] << "\n" << r.err;
    const std::string text = read_file(path);
    EXPECT_EQ(text.find("nan"), std::string::npos) << text.substr(0, 400);
    EXPECT_EQ(text.find("inf"), std::string::npos) << text.substr(0, 400);
    // Read back: the reader refuses non-finite and non-unit rows.
    const RunResult back = run_rotavg({"average", path, "--methods", "qaa"});
    EXPECT_EQ(back.exit_code, 0) << back.err;
  }
}

// Every command with --seed, before the seed.
std::vector<std::vector<std::string>> seeded_commands(const std::string& out) {
  const std::string data = dataset("case2.csv");
  std::vector<std::vector<std::string>> c = {
      {"generate", "case2", "-o", out},
      {"generate", "pendulum", "--frames", "50", "-o", out},
      {"generate", "pendulum-full", "--frames", "50", "-o", out},
      {"generate", "pendulum-markers", "--frames", "50", "-o", out},
      {"average", data, "--methods", "qaa", "--confidence", "0.9", "--bootstrap", "5"}};
#ifdef ROTAVG_HAVE_RENDER
  c.push_back({"render", data, "--methods", "qaa", "--confidence", "0.9", "--bootstrap", "5", "-o",
               out + ".png"});
#endif
  return c;
}

TEST(GenerateBounds, EverySeedIsAWholeNumberIn64Bits) {
  TempDir dir;
  const std::string out = (dir.path() / "x.csv").string();
  for (const std::vector<std::string>& command : seeded_commands(out)) {
    for (const std::string bad : {"-1", "18446744073709551616", "99999999999999999999999", "1.5",
                                  "1e3", "0x10", "+1", " 1", "", "seven", "inf", "nan", "1e300"}) {
      std::vector<std::string> args = command;
      args.insert(args.end(), {"--seed", bad});
      const RunResult r = run_rotavg(args);
      EXPECT_EQ(r.exit_code, 2) << command[0] << " " << command[1] << " --seed '" << bad << "'";
      EXPECT_EQ(r.err.rfind("rotavg: --seed " + bad +
                                ": must be a whole number from 0 to 18446744073709551615",
                            0),
                0u)
          << r.err;
      EXPECT_TRUE(r.out.empty());
      EXPECT_FALSE(fs::exists(out));
      EXPECT_FALSE(fs::exists(out + ".png"));
    }
    for (const std::string good : {"0", "18446744073709551615"}) {
      std::vector<std::string> args = command;
      args.insert(args.end(), {"--seed", good});
      const RunResult r = run_rotavg(args);
      EXPECT_EQ(r.exit_code, 0) << command[0] << " " << command[1] << " --seed " << good << "\n"
                                << r.err;
      fs::remove(out);
      fs::remove(out + ".png");
    }
  }
  // Decimal, not octal (CLI11's own conversion reads 010 as 8); the comment says the seed.
  const RunResult ten = run_rotavg({"generate", "case2", "-n", "5", "--seed", "010"});
  const RunResult also = run_rotavg({"generate", "case2", "-n", "5", "--seed", "10"});
  ASSERT_EQ(ten.exit_code, 0) << ten.err;
  EXPECT_EQ(ten.out, also.out);
  EXPECT_NE(ten.out.find("--seed 10 "), std::string::npos) << ten.out;
  const RunResult top =
      run_rotavg({"generate", "case2", "-n", "5", "--seed", "18446744073709551615"});
  EXPECT_NE(top.out.find("--seed 18446744073709551615 "), std::string::npos) << top.out;
}

TEST(GenerateBounds, CountsAreBoundedAndTheBoundIsInTheHelp) {
  TempDir dir;
  const std::string out = (dir.path() / "x.csv").string();
  const std::vector<std::pair<std::string, std::string>> counted = {
      {"case1", "--count"},
      {"case2", "--count"},
      {"pendulum", "--frames"},
      {"pendulum-full", "--frames"},
      {"pendulum-markers", "--frames"}};
  for (const auto& [command, option] : counted) {
    for (const std::string n : {"1000000000", "10000001", "2147483648", "0", "-1", "true", "1e3"}) {
      const RunResult r = run_rotavg({"generate", command, option, n, "-o", out});
      EXPECT_EQ(r.exit_code, 2) << command << " " << option << " " << n << "\n" << r.err;
      EXPECT_EQ(
          r.err.rfind("rotavg: " + option + " " + n + ": must be a whole number from 1 to 10000000",
                      0),
          0u)
          << r.err;
      EXPECT_FALSE(fs::exists(out));
    }
    const RunResult help = run_rotavg({"generate", command, "--help"});
    EXPECT_NE(help.out.find("1 to 10000000"), std::string::npos) << help.out;
  }
  // -n is --count.
  const RunResult r = run_rotavg({"generate", "case2", "-n", "1000000000"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.err.rfind("rotavg: --count 1000000000: must be", 0), 0u) << r.err;
  // Bootstrap replicates too: each reruns the methods.
  const RunResult boot = run_rotavg(
      {"average", dataset("case2.csv"), "--confidence", "0.9", "--bootstrap", "1000000000"});
  EXPECT_EQ(boot.exit_code, 2);
  EXPECT_EQ(boot.err.rfind("rotavg: --bootstrap 1000000000: must be a whole number: at least 1 "
                           "replicate, at most 1000000",
                           0),
            0u)
      << boot.err;
}

}  // namespace
}  // namespace rotavg::cli_test
