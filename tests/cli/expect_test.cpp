// `rotavg average --expect EXPECTED.json`: a stored --json output of the same
// run passes (exit 0), any difference in status, rotation, count, weighting
// or methods is listed on stderr with exit 1 (stdout stays the results), and
// a malformed or missing expected file is bad input (exit 2, named).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "run_rotavg.hpp"

namespace rotavg::cli_test {
namespace {

using nlohmann::json;

class AverageExpect : public ::testing::Test {
 protected:
  void SetUp() override {
    const RunResult r = run_rotavg({"average", dataset("case1.csv"), "--json"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    stored_ = json::parse(r.out);
  }
  // `average case1.csv ARGS --expect` a copy of the stored output changed by `edit`.
  template <typename Edit>
  RunResult expect_edited(Edit edit, const std::vector<std::string>& args = {}) {
    json doc = stored_;
    edit(doc);
    std::vector<std::string> all{"average", dataset("case1.csv"), "--expect",
                                 dir_.write("expected.json", doc.dump(2))};
    all.insert(all.end(), args.begin(), args.end());
    return run_rotavg(all);
  }
  json& method(json& doc, const std::string& id) {
    for (json& m : doc["methods"])
      if (m["id"] == id) return m;
    throw std::logic_error("no method " + id);
  }
  TempDir dir_;
  json stored_;
};

TEST_F(AverageExpect, TheStoredOutputOfTheSameRunPasses) {
  const RunResult r = expect_edited([](json&) {});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("eu-svd"), std::string::npos) << r.out;  // the table, as without it
  EXPECT_NE(r.err.find("the results match"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("8 methods"), std::string::npos) << r.err;
  // With --json, stdout is still exactly the results document.
  const RunResult j = expect_edited([](json&) {}, {"--json"});
  EXPECT_EQ(j.exit_code, 0) << j.err;
  EXPECT_EQ(json::parse(j.out)["methods"].size(), 8u);
}

TEST_F(AverageExpect, ARotationBeyondTheToleranceFails) {
  // About 0.0573 degrees: 1e-3 rad added to the quaternion's z.
  const auto nudge = [this](json& doc) {
    json& q = method(doc, "qaa")["quat_wxyz"];
    const double w = q[0], z = q[3];
    const double zz = z + 5e-4, n = std::sqrt(w * w + zz * zz);  // case 1: about z only
    q = {w / n, q[1], q[2], zz / n};
  };
  const RunResult r = expect_edited(nudge);
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.out.find("eu-svd"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("rotavg: 1 difference from "), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("\n  qaa rotation: expected ["), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("° apart, tolerance 1e-09°"), std::string::npos) << r.err;
  EXPECT_EQ(expect_edited(nudge, {"--tolerance-deg", "0.1"}).exit_code, 0);
  EXPECT_EQ(expect_edited(nudge, {"--tolerance-deg", "0.01"}).exit_code, 1);
}

TEST_F(AverageExpect, StatusCountWeightingAndMethodsMustMatch) {
  const RunResult r = expect_edited([this](json& doc) {
    doc["input"]["count"] = 51;
    doc["input"]["weighted"] = true;
    doc["input"]["weights_column"] = "w";
    method(doc, "rva")["status"] = "not-converged";
    doc["methods"].erase(doc["methods"].begin());  // eu-svd: not expected
  });
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("rotavg: 4 differences from "), std::string::npos) << r.err;
  for (const char* line : {"\n  input count: expected 51, got 50",
                           "\n  input weighting: expected weighted (w), got unweighted",
                           "\n  rva status: expected not-converged, got ok",
                           "\n  eu-svd result: expected absent, got present"})
    EXPECT_NE(r.err.find(line), std::string::npos) << line << "\n" << r.err;
  // A method expected but not run.
  const RunResult fewer = run_rotavg({"average", dataset("case1.csv"), "--methods", "rva",
                                      "--expect", dir_.write("all.json", stored_.dump())});
  EXPECT_EQ(fewer.exit_code, 1) << fewer.err;
  EXPECT_NE(fewer.err.find("\n  ri-l1 result: expected present, got missing"), std::string::npos)
      << fewer.err;
}

TEST_F(AverageExpect, AMalformedOrMissingExpectedFileIsBadInput) {
  const std::string missing = (dir_.path() / "none.json").string();
  RunResult r = run_rotavg({"average", dataset("case1.csv"), "--expect", missing});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;  // refused before any work
  EXPECT_NE(r.err.find("rotavg: " + missing + ": cannot open"), std::string::npos) << r.err;
  const std::string broken = dir_.write("broken.json", "{\"input\": {\"count\": 50,\n");
  r = run_rotavg({"average", dataset("case1.csv"), "--expect", broken});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("rotavg: " + broken + ":2:1: not JSON"), std::string::npos) << r.err;
  r = expect_edited([](json& doc) { doc["methods"][0].erase("status"); });
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("expected.json: methods[0] (eu-svd): has no \"status\""), std::string::npos)
      << r.err;
  r = run_rotavg({"average", dataset("case1.csv"), "--expect", dataset("case1.csv")});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("case1.csv:1:1: not JSON"), std::string::npos) << r.err;
}

TEST_F(AverageExpect, ToleranceNeedsExpectAndANonNegativeValue) {
  RunResult r = run_rotavg({"average", dataset("case1.csv"), "--tolerance-deg", "1"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--tolerance-deg requires --expect"), std::string::npos) << r.err;
  for (const char* bad : {"-1", "nan", "x"}) {
    r = expect_edited([](json&) {}, {"--tolerance-deg", bad});
    EXPECT_EQ(r.exit_code, 2) << bad;
    EXPECT_NE(r.err.find("--tolerance-deg"), std::string::npos) << bad << ": " << r.err;
  }
}

}  // namespace
}  // namespace rotavg::cli_test
