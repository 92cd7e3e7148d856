// The command line's shared input options and load_input's warnings.
#include "cli/input_options.hpp"

#include "io_test_util.hpp"

namespace {

// CLI11 takes the arguments of a vector in reverse order.
void parse_args(CLI::App& app, std::vector<std::string> args) {
  std::reverse(args.begin(), args.end());
  app.parse(args);
}

TEST(InputOptions, ParsesEveryOption) {
  CLI::App app;
  rotavg::cli::InputOptions in;
  rotavg::cli::add_input_options(app, in);
  parse_args(app, {"--orthonormalize", "--label", "time", "--weights", "3", "--degrees", "--format",
                   "euler-ZYX", "data.csv"});
  EXPECT_EQ(in.path, "data.csv");
  EXPECT_EQ(in.read.format, "euler-ZYX");
  EXPECT_TRUE(in.read.degrees);
  EXPECT_EQ(in.read.weights_column, "3");
  EXPECT_EQ(in.read.label_column, "time");
  EXPECT_TRUE(in.read.orthonormalize);
}

TEST(InputOptions, DefaultsAndBadValues) {
  CLI::App app;
  rotavg::cli::InputOptions in;
  rotavg::cli::add_input_options(app, in);
  parse_args(app, {"-"});
  EXPECT_EQ(in.path, "-");
  EXPECT_EQ(in.read.format, "auto");
  EXPECT_FALSE(in.read.degrees);
  parse_args(app, {"--format", "Quat-XYZW", "x.csv"});
  EXPECT_EQ(in.read.format, "quat-xyzw");
  EXPECT_THROW(parse_args(app, {"--format", "euler-Zyx", "x.csv"}), CLI::ValidationError);
  EXPECT_THROW(parse_args(app, {"--format", "quaternion", "x.csv"}), CLI::ValidationError);
  CLI::App missing;
  rotavg::cli::InputOptions in2;
  rotavg::cli::add_input_options(missing, in2);
  EXPECT_THROW(parse_args(missing, {}), CLI::RequiredError);
  EXPECT_NE(missing.help().find("euler-ZYX"), std::string::npos);
}

TEST(InputOptions, LoadInputPrintsWarnings) {
  iotest::TempDir dir;
  rotavg::cli::InputOptions in;
  in.path = dir.write("w.csv", "qw,qx,qy,qz\n1.0000002,0,0,0\n");
  testing::internal::CaptureStderr();
  const auto r = rotavg::cli::load_input(in);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(r.set.size(), 1u);
  EXPECT_EQ(err.rfind("rotavg: warning: " + in.path + ":2:1: quaternion norm", 0), 0u) << err;
}

}  // namespace
