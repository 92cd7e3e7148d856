// request::analyse_groups on the two real tables (drill: 144 groups, nickel:
// 3449 locations): each group's result is the same bits as its rows read and
// averaged alone, for any thread count; the selection applies within each
// group; the JSON, CSV and --expect record of the groups.
#include "rotavg/core/request/analyse_groups.hpp"

#include <gtest/gtest.h>
#include <omp.h>
#include <zlib.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "rotavg/core/group_results.hpp"
#include "test_support/read_file.hpp"
#include "test_support/temp_dir.hpp"

namespace {

using rotavg::MethodResult;
using rotavg::request::AnalysisRequest;
using rotavg::request::GroupedAnalysis;
using rotavg::test_support::TempDir;

const std::string kTables = ROTAVG_TABLES;
const char* kMethods = "eu-svd,eu-pd,ri-m,ri-rv,qaa,rva,ri-l1";

std::string gunzip(const std::string& path) {
  gzFile f = gzopen(path.c_str(), "rb");
  EXPECT_NE(f, nullptr) << path;
  std::string text;
  char buf[1 << 16];
  int n = 0;
  while (f != nullptr && (n = gzread(f, buf, sizeof buf)) > 0) text.append(buf, std::size_t(n));
  if (f != nullptr) gzclose(f);
  return text;
}

AnalysisRequest drill_request(const std::string& path) {
  AnalysisRequest r;
  r.path = path;
  r.read.format = "quat-wxyz";
  r.read.columns = "Q1,Q2,Q3,Q4";
  r.read.drop_missing = true;
  r.read.group_by = "Subject,Joint,Position";
  r.methods.methods = kMethods;
  return r;
}

AnalysisRequest nickel_request(const std::string& path) {
  AnalysisRequest r;
  r.path = path;
  r.read.drop_missing = true;
  r.read.skip_invalid = true;
  r.read.group_by = "location";
  r.methods.methods = kMethods;
  return r;
}

// The lines of each key (the first `key_fields` fields of a line) in file order.
std::vector<std::pair<std::string, std::string>> lines_by_key(const std::string& text,
                                                              int key_fields, std::string& header) {
  std::istringstream in(text);
  std::getline(in, header);
  std::vector<std::pair<std::string, std::string>> groups;
  std::string line;
  while (std::getline(in, line)) {
    std::size_t at = 0;
    for (int k = 0; k < key_fields; ++k) at = line.find(',', at) + 1;
    const std::string key = line.substr(0, at);
    if (groups.empty() || groups.back().first != key) {
      bool found = false;
      for (auto& g : groups) {
        if (g.first == key) {
          g.second += line + "\n";
          found = true;
        }
      }
      if (found) continue;
      groups.push_back({key, ""});
    }
    groups.back().second += line + "\n";
  }
  return groups;
}

void expect_same_bits(const std::vector<MethodResult>& a, const std::vector<MethodResult>& b,
                      const std::string& where) {
  ASSERT_EQ(a.size(), b.size()) << where;
  for (std::size_t k = 0; k < a.size(); ++k) {
    EXPECT_EQ(a[k].id, b[k].id) << where;
    EXPECT_EQ(a[k].status, b[k].status) << where << " " << a[k].id;
    EXPECT_EQ(a[k].iterations, b[k].iterations) << where << " " << a[k].id;
    for (int c = 0; c < 4; ++c)
      EXPECT_EQ(a[k].rotation.coeffs()[c], b[k].rotation.coeffs()[c]) << where << " " << a[k].id;
    EXPECT_EQ(a[k].residual.rms, b[k].residual.rms) << where << " " << a[k].id;
  }
}

// Every group against its rows written to a file of their own and analysed alone.
void expect_groups_alone(const GroupedAnalysis& grouped, const AnalysisRequest& request,
                         const std::string& text, int key_fields) {
  std::string header;
  const auto lines = lines_by_key(text, key_fields, header);
  ASSERT_EQ(lines.size(), grouped.groups.size());
  const TempDir dir;
  AnalysisRequest alone = request;
  alone.read.group_by.clear();
  alone.path = dir.path("group.csv");
  for (std::size_t g = 0; g < lines.size(); ++g) {
    const std::string where = "group " + std::to_string(g + 1) + " " + lines[g].first;
    dir.write("group.csv", header + "\n" + lines[g].second);
    const rotavg::request::GroupResult& got = grouped.groups[g];
    try {
      const rotavg::request::Analysis a = rotavg::request::analyse(alone);
      EXPECT_EQ(got.count, a.input.set.size()) << where;
      EXPECT_EQ(got.missing, a.input.dropped.missing) << where;
      EXPECT_EQ(got.invalid, a.input.dropped.invalid) << where;
      expect_same_bits(got.results, a.results, where);
    } catch (const rotavg::io::InputError& e) {  // every row dropped
      EXPECT_NE(std::string(e.what()).find("every data row was dropped"), std::string::npos);
      EXPECT_EQ(got.count, 0u) << where;
      EXPECT_EQ(got.failure, "no samples") << where;
      for (const MethodResult& r : got.results) EXPECT_EQ(r.status, rotavg::Status::failed);
    } catch (const std::invalid_argument& e) {  // the selection refused
      EXPECT_EQ(got.failure, e.what()) << where;
    }
    if (::testing::Test::HasFailure()) return;
  }
}

TEST(AnalyseGroups, DrillGroupsAreTheirRowsAveragedAlone) {
  const AnalysisRequest r = drill_request(kTables + "/drill.csv");
  const GroupedAnalysis a = rotavg::request::analyse_groups(r);
  ASSERT_EQ(a.groups.size(), 144u);
  EXPECT_EQ(a.rows(), 720u);
  EXPECT_EQ(a.input.dropped.missing, 106u);
  expect_groups_alone(a, r, rotavg::test_support::read_file(r.path), 3);
}

TEST(AnalyseGroups, NickelLocationsAreTheirRowsAveragedAlone) {
  const TempDir dir;
  const std::string text = gunzip(kTables + "/nickel.csv.gz");
  const AnalysisRequest r = nickel_request(dir.write("nickel.csv", text));
  const GroupedAnalysis a = rotavg::request::analyse_groups(r);
  ASSERT_EQ(a.groups.size(), 3449u);
  EXPECT_EQ(a.rows(), 48286u);
  EXPECT_EQ(a.input.dropped.missing, 6046u);
  EXPECT_EQ(a.input.dropped.invalid, 1478u);
  expect_groups_alone(a, r, text, 1);
}

TEST(AnalyseGroups, TheSelectionAppliesWithinEachGroup) {
  AnalysisRequest r = drill_request(kTables + "/drill.csv");
  r.selection.rows = "1:4";  // rows 1..3 of each group; groups of fewer rows say why
  const GroupedAnalysis a = rotavg::request::analyse_groups(r);
  std::size_t selected = 0, refused = 0;
  for (const auto& g : a.groups) {
    if (g.failure.empty()) selected += g.selected() == 3;
    refused += !g.failure.empty() && g.count > 0;
  }
  EXPECT_GT(selected, 100u);
  EXPECT_GT(refused, 0u);
  expect_groups_alone(a, r, rotavg::test_support::read_file(r.path), 3);
}

TEST(AnalyseGroups, TheSameBitsForAnyThreadCount) {
  const TempDir dir;
  const AnalysisRequest r =
      nickel_request(dir.write("nickel.csv", gunzip(kTables + "/nickel.csv.gz")));
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const GroupedAnalysis one = rotavg::request::analyse_groups(r);
  omp_set_num_threads(4);
  const GroupedAnalysis four = rotavg::request::analyse_groups(r);
  omp_set_num_threads(threads);
  ASSERT_EQ(one.groups.size(), four.groups.size());
  for (std::size_t g = 0; g < one.groups.size(); ++g) {
    expect_same_bits(one.groups[g].results, four.groups[g].results, "group " + std::to_string(g));
    if (::testing::Test::HasFailure()) return;
  }
}

TEST(AnalyseGroups, JsonCsvAndRecordOfTheGroups) {
  const GroupedAnalysis a = rotavg::request::analyse_groups(drill_request(kTables + "/drill.csv"));
  const nlohmann::json doc = rotavg::grouped_results_to_json(a, "all");
  EXPECT_EQ(doc["input"]["rows"], 720);
  EXPECT_EQ(doc["input"]["groups"], 144);
  EXPECT_EQ(doc["input"]["dropped"]["missing"], 106);
  EXPECT_EQ(doc["input"]["dropped"]["invalid"], 0);
  ASSERT_EQ(doc["groups"].size(), 144u);
  const nlohmann::json& first = doc["groups"][0];
  EXPECT_EQ(first["key"], (nlohmann::json{{"Subject", "1"}, {"Joint", "1"}, {"Position", "1"}}));
  EXPECT_EQ(first["input"]["count"], 5);
  EXPECT_EQ(first["methods"].size(), 7u);
  EXPECT_TRUE(first.contains("dispersion") && first.contains("outliers"));
  std::size_t empty = 0;
  for (const auto& g : doc["groups"]) {
    if (g["input"]["count"] != 0) continue;
    ++empty;
    EXPECT_EQ(g["input"]["dropped"]["missing"], 5);
    for (const auto& m : g["methods"]) EXPECT_EQ(m["message"], "no samples");
  }
  EXPECT_GT(empty, 0u);

  const std::string csv = rotavg::grouped_results_csv(a);
  EXPECT_EQ(csv.rfind("Subject,Joint,Position,count,id,status,", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 1 + 144 * 7);

  // The record read back from the JSON matches; a changed group is named.
  const rotavg::ResultsRecord got = rotavg::record_of(a, "all");
  EXPECT_TRUE(rotavg::differences(rotavg::record_from_json(doc), got).empty());
  nlohmann::json changed = doc;
  changed["groups"][3]["methods"][0]["quat_wxyz"] = {1.0, 0.0, 0.0, 0.0};
  const auto found = rotavg::differences(rotavg::record_from_json(changed), got);
  ASSERT_EQ(found.size(), 1u);
  EXPECT_EQ(found[0].method, "group 4 (Subject=1, Joint=1, Position=4) eu-svd");
}

}  // namespace
