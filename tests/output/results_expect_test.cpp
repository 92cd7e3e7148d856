// `rotavg average --expect`'s comparison (rotavg/core/results_expect.hpp): a
// document read back matches the run that wrote it, each kind of difference
// is found and said, and a malformed document is refused with its file name.
#include "rotavg/core/results_expect.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "rotavg/core/angles.hpp"
#include "rotavg/core/generators.hpp"
#include "rotavg/core/io/input_error.hpp"
#include "test_support/temp_dir.hpp"

namespace rotavg {
namespace {

using nlohmann::json;

struct Outcome {
  InputSummary input;
  std::vector<MethodResult> results;
};

// Test case 3: ri-m, qaa and rva carry caveats; every method has a rotation.
Outcome case3_run() {
  Outcome run;
  const RotationSet set = generate_case3();
  run.input = {"case3.csv", "quat-wxyz", set.size(), false, ""};
  run.results = average_all(parse_method_list("all"), set);
  return run;
}

json document(const Outcome& run) {
  return json::parse(results_to_json(run.input, run.results).dump());
}

std::vector<ResultDifference> diff(const json& expected, const Outcome& got, double tol = 1e-9) {
  return differences(record_from_json(expected), record_of(got.input, got.results), tol);
}

std::string described(const std::vector<ResultDifference>& found) {
  std::string s;
  for (const ResultDifference& d : found) s += describe(d) + "\n";
  return s;
}

json& method(json& doc, const std::string& id) {
  for (json& m : doc["methods"])
    if (m["id"] == id) return m;
  throw std::logic_error("no method " + id);
}

TEST(ResultsExpect, ADocumentMatchesTheRunThatWroteIt) {
  const Outcome run = case3_run();
  EXPECT_TRUE(diff(document(run), run, 0.0).empty()) << described(diff(document(run), run, 0.0));
}

// A result's quaternion is unit to rounding only: read back, it is the same
// rotation to the last bit, not a normalised neighbour 1e-16 degrees away.
TEST(ResultsExpect, ANearlyUnitQuaternionMatchesAtToleranceZero) {
  Outcome run = case3_run();
  for (MethodResult& m : run.results) m.rotation.coeffs() *= 1.0 + 3e-13;
  const auto found = diff(document(run), run, 0.0);
  EXPECT_TRUE(found.empty()) << described(found);
}

TEST(ResultsExpect, QuaternionSignDoesNotMatter) {
  const Outcome run = case3_run();
  json doc = document(run);
  for (json& m : doc["methods"])
    for (json& c : m["quat_wxyz"]) c = -c.get<double>();
  EXPECT_TRUE(diff(doc, run, 0.0).empty()) << described(diff(doc, run, 0.0));
}

// The geodesic angle is exact at tiny angles: 1e-10 degrees passes the default
// tolerance of 1e-9, 1e-8 degrees does not.
TEST(ResultsExpect, RotationsDifferByGeodesicAngleBeyondTheTolerance) {
  const Outcome run = case3_run();
  for (const double deg : {1e-10, 1e-8, 1e-3}) {
    Outcome moved = run;
    MethodResult& rva = moved.results[5];
    ASSERT_EQ(rva.id, "rva");
    rva.rotation = rva.rotation * quat_from_rotvec(Vec3(0, 1, 0) * deg * kPi / 180.0);
    const auto found = diff(document(run), moved);
    if (deg < 1e-9) {
      EXPECT_TRUE(found.empty()) << deg << ": " << described(found);
      continue;
    }
    ASSERT_EQ(found.size(), 1u) << described(found);
    EXPECT_EQ(found[0].method, "rva");
    EXPECT_EQ(found[0].field, "rotation");
    EXPECT_NE(found[0].expected, found[0].got);
    char apart[32];
    std::snprintf(apart, sizeof apart, "%.3g° apart", deg);
    EXPECT_NE(found[0].note.find(apart), std::string::npos) << found[0].note;
    EXPECT_TRUE(diff(document(run), moved, 2 * deg).empty()) << deg;
  }
}

TEST(ResultsExpect, StatusCountWeightingAndMethodsAreCompared) {
  const Outcome run = case3_run();
  json doc = document(run);
  doc["input"]["count"] = 4;
  doc["input"]["weighted"] = true;
  doc["input"]["weights_column"] = "weight";
  json& qaa = method(doc, "qaa");
  qaa["status"] = "failed";
  qaa["quat_wxyz"] = nullptr;
  json& methods = doc["methods"];
  methods.erase(methods.begin() + 6);  // ri-l1: not expected
  json added = method(doc, "rva");
  added["id"] = "new-method";  // expected, not there
  methods.push_back(added);
  const auto found = diff(doc, run);
  EXPECT_EQ(described(found),
            "input count: expected 4, got 3\n"
            "input weighting: expected weighted (weight), got unweighted\n"
            "qaa status: expected failed, got ok\n"
            "new-method result: expected present, got missing\n"
            "ri-l1 result: expected absent, got present\n");
}

TEST(ResultsExpect, ANegativeOrNanToleranceIsRefused) {
  const Outcome run = case3_run();
  EXPECT_THROW(diff(document(run), run, -1.0), std::invalid_argument);
  EXPECT_THROW(diff(document(run), run, std::nan("")), std::invalid_argument);
}

// Each broken member is named in the message.
TEST(ResultsExpect, MalformedDocumentsSayWhatIsWrong) {
  const json good = document(case3_run());
  const auto message = [](const json& doc) -> std::string {
    try {
      record_from_json(doc);
    } catch (const std::invalid_argument& e) {
      return e.what();
    }
    return "accepted";
  };
  json doc = good;
  doc.erase("input");
  EXPECT_EQ(message(doc), "the document: has no \"input\"");
  doc = good;
  doc["input"]["count"] = -3;
  EXPECT_EQ(message(doc), "input: \"count\" is not a whole number");
  doc = good;
  doc["input"]["weighted"] = true;
  EXPECT_EQ(message(doc), "input: weighted, but \"weights_column\" is no name");
  doc = good;
  doc["methods"][1]["status"] = "okay";
  EXPECT_EQ(message(doc),
            "methods[1] (eu-pd): \"status\" is \"okay\", not \"ok\", \"not-converged\" or "
            "\"failed\"");
  doc = good;
  doc["methods"][2]["quat_wxyz"] = {1.0, 1.0, 0.0, 0.0};
  EXPECT_NE(message(doc).find("methods[2] (ri-m): \"quat_wxyz\" is not a unit quaternion"),
            std::string::npos)
      << message(doc);
  doc = good;
  doc["methods"][2]["quat_wxyz"] = {1.0, 0.0, 0.0};
  EXPECT_EQ(message(doc), "methods[2] (ri-m): \"quat_wxyz\" is not an array of four numbers");
  doc = good;
  doc["methods"][0]["status"] = "failed";
  EXPECT_EQ(message(doc), "methods[0] (eu-svd): a failed method has a \"quat_wxyz\"");
  doc = good;
  doc["methods"][0]["quat_wxyz"] = nullptr;
  EXPECT_EQ(message(doc), "methods[0] (eu-svd): \"quat_wxyz\" is null, but the status is ok");
  doc = good;
  doc["methods"][3]["id"] = "eu-svd";
  EXPECT_EQ(message(doc), "methods[3] (eu-svd): the method is listed twice");
  doc = good;
  doc["methods"] = json::object();
  EXPECT_EQ(message(doc), "methods: is not an array");
  EXPECT_EQ(message(json::array()), "the document: is not an object");
}

class ResultsFile : public ::testing::Test {
 protected:
  std::string write(const std::string& name, const std::string& text) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << text;
    return path;
  }
  // The message of the io::InputError reading `path` throws.
  static std::string refusal(const std::string& path) {
    try {
      read_results_record(path);
    } catch (const io::InputError& e) {
      EXPECT_EQ(e.file, path);
      return e.what();
    }
    return "accepted";
  }
  test_support::TempDir tmp_{"expect"};
  const std::filesystem::path dir_ = tmp_.path();
};

TEST_F(ResultsFile, ReadsWhatResultsToJsonWrote) {
  const Outcome run = case3_run();
  const std::string path = write("r.json", results_to_json(run.input, run.results).dump(2));
  const auto found = differences(read_results_record(path), record_of(run.input, run.results), 0.0);
  EXPECT_TRUE(found.empty()) << described(found);
}

TEST_F(ResultsFile, SyntaxErrorsHaveLineAndColumn) {
  const std::string path = write("bad.json", "{\n  \"input\": {\"count\": 3,}\n}\n");
  const std::string what = refusal(path);
  EXPECT_EQ(what.rfind(path + ":2:", 0), 0u) << what;
  EXPECT_NE(what.find("not JSON"), std::string::npos) << what;
  EXPECT_EQ(what.find("json.exception"), std::string::npos) << what;
}

TEST_F(ResultsFile, EmptyMissingAndDirectoryAreRefused) {
  EXPECT_NE(refusal(write("empty.json", "")).find("not JSON"), std::string::npos);
  EXPECT_NE(refusal((dir_ / "none.json").string()).find("cannot open"), std::string::npos);
  EXPECT_NE(refusal(dir_.string()).find("is a directory"), std::string::npos);
  const std::string shape = refusal(write("shape.json", "{\"methods\": []}"));
  EXPECT_NE(shape.find("has no \"input\""), std::string::npos) << shape;
  EXPECT_NE(shape.find("rotavg average --json"), std::string::npos) << shape;
}

}  // namespace
}  // namespace rotavg
