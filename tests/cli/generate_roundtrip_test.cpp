// `rotavg generate` then `rotavg average`: the file a user writes reads back to the
// paper's closed form, and a failed write leaves nothing behind.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "rotavg/core/angles.hpp"
#include "run_rotavg.hpp"

namespace rotavg::cli_test {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

double angle_of(const json& doc, const std::string& id) {
  for (const json& m : doc.at("methods"))
    if (m.at("id") == id) return m.at("angle_rad").get<double>();
  ADD_FAILURE() << "no " << id;
  return NAN;
}

TEST(CliGenerate, Case1RoundTripGivesEq29) {
  TempDir dir;
  const std::string path = (dir.path() / "x.csv").string();
  const RunResult gen = run_rotavg({"generate", "case1", "-o", path});
  ASSERT_EQ(gen.exit_code, 0) << gen.err;
  const RunResult avg = run_rotavg({"average", path, "--json"});
  ASSERT_EQ(avg.exit_code, 0) << avg.err;
  const json doc = json::parse(avg.out);
  EXPECT_EQ(doc.at("input").at("count"), 50);
  const double theta = kPi / 4, alpha = kPi / 3;
  const double eq29 = 2 * std::atan(std::cos(alpha) * std::tan(theta / 2));  // Eq. 29
  for (const char* id : {"eu-svd", "eu-pd", "ri-m", "ri-rv", "qaa"})
    EXPECT_NEAR(angle_of(doc, id), eq29, 1e-10) << id;
  EXPECT_NEAR(angle_of(doc, "rva"), theta * std::cos(alpha), 1e-10);  // Eq. 19 on a cone
}

TEST(CliGenerate, Case1OtherParametersAndFormat) {
  TempDir dir;
  const std::string path = (dir.path() / "m.csv").string();
  const RunResult gen = run_rotavg({"generate", "case1", "-n", "17", "--theta", "2*pi/3", "--alpha",
                                    "0.4", "--format", "matrix", "-o", path});
  ASSERT_EQ(gen.exit_code, 0) << gen.err;
  const RunResult avg = run_rotavg({"average", path, "--json", "--methods", "ri-rv,eu-svd"});
  ASSERT_EQ(avg.exit_code, 0) << avg.err;
  const json doc = json::parse(avg.out);
  EXPECT_EQ(doc.at("input").at("format"), "matrix");
  const double eq29 = 2 * std::atan(std::cos(0.4) * std::tan(kPi / 3));  // Eq. 29
  EXPECT_NEAR(angle_of(doc, "ri-rv"), eq29, 1e-10);
  EXPECT_NEAR(angle_of(doc, "eu-svd"), eq29, 1e-10);
}

// Every output format reads back to the same average (Euler files need --format).
TEST(CliGenerate, EveryFormatRoundTrips) {
  TempDir dir;
  auto rotvec_of = [](const std::vector<std::string>& args) {
    const RunResult r = run_rotavg(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const json doc = json::parse(r.out);
    const json& m = doc.at("methods").at(0);
    return std::vector<double>(m.at("rotvec").begin(), m.at("rotvec").end());
  };
  const std::vector<double> want =
      rotvec_of({"average", dataset("case2.csv"), "--json", "--methods", "ri-rv"});
  for (const char* format : {"matrix", "quat-wxyz", "quat-xyzw", "rotvec", "axis-angle",
                             "euler-ZYX", "euler-zyx", "euler-XYX", "euler-zxz"}) {
    SCOPED_TRACE(format);
    const std::string path = (dir.path() / (std::string(format) + ".csv")).string();
    const RunResult gen = run_rotavg({"generate", "case2", "--format", format, "-o", path});
    ASSERT_EQ(gen.exit_code, 0) << gen.err;
    std::vector<std::string> args{"average", path, "--json", "--methods", "ri-rv"};
    if (std::string(format).rfind("euler-", 0) == 0) {
      args.insert(args.end(), {"--format", format});
    }
    const std::vector<double> got = rotvec_of(args);
    ASSERT_EQ(got.size(), 3u);
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(got[i], want[i], 1e-12) << i;
  }
}

TEST(CliGenerate, UnwritableOutputExits2AndLeavesNoFile) {
  const std::string path = "/nonexistent/dir/x.csv";
  const RunResult r = run_rotavg({"generate", "case1", "-o", path});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find(path), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path));
}

TEST(CliGenerate, OutputIntoADirectoryPathExits2) {
  TempDir dir;
  const RunResult r = run_rotavg({"generate", "case3", "-o", dir.path().string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_TRUE(fs::is_directory(dir.path()));
}

}  // namespace
}  // namespace rotavg::cli_test
