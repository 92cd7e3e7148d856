// `rotavg average --confidence`: the JSON shape of the regions and of the
// dispersion, the bootstrap's reproducibility, and bad levels and counts.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "run_rotavg.hpp"

namespace rotavg::cli_test {
namespace {

using nlohmann::json;

json average_json(std::vector<std::string> args) {
  args.insert(args.begin(), "average");
  args.push_back("--json");
  const RunResult r = run_rotavg(args);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return json::parse(r.out);
}

void expect_matrix3(const json& m) {
  ASSERT_TRUE(m.is_array() && m.size() == 3) << m;
  for (const json& row : m) {
    ASSERT_TRUE(row.is_array() && row.size() == 3) << m;
    for (const json& x : row) EXPECT_TRUE(x.is_number()) << m;
  }
}

TEST(ConfidenceCli, JsonRegionOfEveryMethod) {
  const json doc = average_json({dataset("case2.csv"), "--confidence", "0.9"});
  ASSERT_EQ(doc.at("methods").size(), 8u);
  for (const json& m : doc.at("methods")) {
    SCOPED_TRACE(m.at("id").get<std::string>());
    const json& c = m.at("confidence");
    ASSERT_TRUE(c.is_object()) << m.at("message");
    EXPECT_EQ(c.at("level"), 0.9);
    EXPECT_EQ(c.at("kind"), "asymptotic");
    EXPECT_TRUE(c.at("replicates").is_null());
    EXPECT_TRUE(c.at("seed").is_null());
    expect_matrix3(c.at("covariance_deg2"));
    expect_matrix3(c.at("directions"));
    ASSERT_EQ(c.at("semi_axes_deg").size(), 3u);
    const double a0 = c.at("semi_axes_deg")[0], a1 = c.at("semi_axes_deg")[1],
                 a2 = c.at("semi_axes_deg")[2];
    EXPECT_GE(a0, a1);
    EXPECT_GE(a1, a2);
    EXPECT_GT(a2, 0.0);
    const double low = c.at("angle_interval_deg")[0], high = c.at("angle_interval_deg")[1];
    EXPECT_LT(low, m.at("angle_deg").get<double>());
    EXPECT_GT(high, m.at("angle_deg").get<double>());
    EXPECT_GT(c.at("axis_cone_deg").get<double>(), 0.0);
    EXPECT_LE(c.at("axis_cone_deg").get<double>(), 180.0);
  }
  const json& d = doc.at("dispersion");
  EXPECT_EQ(d.at("about"), "ri-rv");
  ASSERT_EQ(d.at("std_deg").size(), 3u);
  expect_matrix3(d.at("axes"));
}

TEST(ConfidenceCli, NullWhenNotAskedOrNotAvailable) {
  const json plain = average_json({dataset("case2.csv")});  // kept: the loop refers into it
  for (const json& m : plain.at("methods")) EXPECT_TRUE(m.at("confidence").is_null());
  // Three samples: fewer than four effective samples, said in the message.
  const json doc = average_json({dataset("case3.csv"), "--confidence", "0.95"});
  for (const json& m : doc.at("methods")) {
    EXPECT_TRUE(m.at("confidence").is_null());
    if (m.at("status") == "failed") continue;
    EXPECT_NE(m.at("message").get<std::string>().find("no confidence region: "), std::string::npos)
        << m.at("message");
  }
}

TEST(ConfidenceCli, BootstrapIsTheSameForASeed) {
  const std::vector<std::string> args{dataset("case2.csv"),
                                      "--methods",
                                      "ri-rv,qaa",
                                      "--confidence",
                                      "0.95",
                                      "--bootstrap",
                                      "200",
                                      "--seed",
                                      "42"};
  const json a = average_json(args), b = average_json(args);
  std::vector<std::string> other = args;
  other.back() = "43";
  const json c = average_json(other);
  for (std::size_t i = 0; i < 2; ++i) {
    const json& ra = a.at("methods")[i].at("confidence");
    EXPECT_EQ(ra.at("kind"), "bootstrap");
    EXPECT_EQ(ra.at("replicates"), 200);
    EXPECT_EQ(ra.at("seed"), 42);
    EXPECT_EQ(ra, b.at("methods")[i].at("confidence"));
    EXPECT_NE(ra.at("covariance_deg2"), c.at("methods")[i].at("confidence").at("covariance_deg2"));
  }
}

TEST(ConfidenceCli, TextShowsTheRegionsAndTheDispersion) {
  const RunResult r = run_rotavg({"average", dataset("case2.csv"), "--confidence", "0.95"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("Confidence regions, 95% asymptotic"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Dispersion of the samples about ri-rv"), std::string::npos) << r.out;
}

TEST(ConfidenceCli, BadLevelOrCountIsAUsageError) {
  const std::string data = dataset("case2.csv");
  for (const std::vector<std::string>& bad : {std::vector<std::string>{"--confidence", "0"},
                                              {"--confidence", "1"},
                                              {"--confidence", "1.5"},
                                              {"--confidence", "-0.1"},
                                              {"--confidence", "nan"},
                                              {"--confidence", "0.9", "--bootstrap", "0"},
                                              {"--confidence", "0.9", "--bootstrap", "-3"},
                                              {"--bootstrap", "10"},
                                              {"--confidence", "0.9", "--seed", "3"}}) {
    std::vector<std::string> args{"average", data};
    args.insert(args.end(), bad.begin(), bad.end());
    const RunResult r = run_rotavg(args);
    EXPECT_EQ(r.exit_code, 2) << bad[0] << " " << bad[1];
    EXPECT_TRUE(r.out.empty());
    EXPECT_NE(r.err.find("--"), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace rotavg::cli_test
