// `rotavg average` as a table: a row per method, --methods, --weights, standard input,
// and files as spreadsheets write them (CRLF, a UTF-8 byte-order mark).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "rotavg/core/angles.hpp"
#include "run_rotavg.hpp"

namespace rotavg::cli_test {
namespace {

using nlohmann::json;

const std::set<std::string> kIds = {"eu-svd", "eu-pd", "ri-m",  "ri-rv",
                                    "qaa",    "rva",   "ri-l1", "ri-trim"};

// method id -> the table row's fields, for every row that starts with a method id.
std::map<std::string, std::vector<std::string>> table_rows(const std::string& out) {
  std::map<std::string, std::vector<std::string>> rows;
  std::istringstream lines(out);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream fields(line);
    std::vector<std::string> f;
    for (std::string w; fields >> w;) f.push_back(w);
    if (f.size() >= 2 && kIds.count(f[0])) {
      EXPECT_EQ(rows.count(f[0]), 0u) << "two rows for " << f[0] << "\n" << out;
      rows[f[0]] = f;
    }
  }
  return rows;
}

class CliTableDataset : public ::testing::TestWithParam<const char*> {};

TEST_P(CliTableDataset, PrintsARowPerMethod) {
  const RunResult r = run_rotavg({"average", dataset(std::string(GetParam()) + ".csv")});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto rows = table_rows(r.out);
  EXPECT_EQ(rows.size(), kIds.size()) << r.out;
  for (const auto& [id, f] : rows) {
    EXPECT_TRUE(f[1] == "ok" || f[1] == "ok*" || f[1] == "failed" || f[1] == "not-converged") << id;
    if (f[1] == "ok" || f[1] == "ok*") {  // angle in rad and deg agree
      ASSERT_GE(f.size(), 4u);
      EXPECT_NEAR(std::stod(f[2]) * 180.0 / kPi, std::stod(f[3]), 1e-3) << id;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Bundled, CliTableDataset,
                         ::testing::Values("case1", "case2", "case3", "pendulum"));

json average_json(const std::vector<std::string>& args, const std::string& stdin_path = "") {
  std::vector<std::string> a{"average"};
  a.insert(a.end(), args.begin(), args.end());
  a.push_back("--json");
  const RunResult r = run_rotavg(a, stdin_path);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return json::parse(r.out);
}

std::vector<std::string> ids_of(const json& doc) {
  std::vector<std::string> ids;
  for (const json& m : doc.at("methods")) ids.push_back(m.at("id"));
  return ids;
}

double angle_of(const json& doc, const std::string& id) {
  for (const json& m : doc.at("methods"))
    if (m.at("id") == id) return m.at("angle_rad").get<double>();
  ADD_FAILURE() << "no " << id;
  return NAN;
}

TEST(CliAverage, MethodsSelectsExactlyThose) {
  const json doc = average_json({dataset("case1.csv"), "--methods", "ri-rv,qaa"});
  EXPECT_EQ(ids_of(doc), (std::vector<std::string>{"ri-rv", "qaa"}));
  const RunResult table = run_rotavg({"average", dataset("case1.csv"), "--methods", "rva"});
  ASSERT_EQ(table.exit_code, 0) << table.err;
  const auto rows = table_rows(table.out);
  ASSERT_EQ(rows.size(), 1u) << table.out;
  EXPECT_EQ(rows.begin()->first, "rva");
}

TEST(CliAverage, UnknownMethodExits2NamingIt) {
  const RunResult r = run_rotavg({"average", dataset("case1.csv"), "--methods", "ri-rv,nope"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_NE(r.err.find("nope"), std::string::npos) << r.err;
}

// `all` is a valid selection; combined with an id it must either work or be refused
// coherently, never as "unknown method 'all'; known: all, ...".
TEST(CliAverage, AllInAListIsNotCalledUnknown) {
  const RunResult r = run_rotavg({"average", dataset("case1.csv"), "--methods", "all,qaa"});
  if (r.exit_code == 0) {
    EXPECT_EQ(table_rows(r.out).size(), kIds.size()) << r.out;
  } else {
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_EQ(r.err.find("unknown method 'all'"), std::string::npos) << r.err;
  }
}

// Identity with weight 1 and 90 deg about z with weight 3: rotations about one axis, so
// the Riemannian mean and the rotation-vector mean are the weighted mean angle, 67.5 deg.
TEST(CliAverage, WeightsColumnByNameAndNumber) {
  TempDir dir;
  const std::string path = dir.write(
      "w.csv", "qw,qx,qy,qz,weight\n1,0,0,0,1\n0.70710678118654757,0,0,0.70710678118654757,3\n");
  const double weighted = 0.75 * kPi / 2, plain = 0.5 * kPi / 2;
  for (const char* col : {"weight", "5"}) {
    SCOPED_TRACE(col);
    const json doc = average_json({path, "--weights", col, "--methods", "ri-rv,rva"});
    EXPECT_EQ(doc.at("input").at("weighted"), true);
    EXPECT_NEAR(angle_of(doc, "ri-rv"), weighted, 1e-12);
    EXPECT_NEAR(angle_of(doc, "rva"), weighted, 1e-12);
  }
  // The column named weight is used without --weights, and said so; `none` ignores it.
  const json by_default = average_json({path, "--methods", "ri-rv"});
  EXPECT_EQ(by_default.at("input").at("weights_column"), "weight");
  EXPECT_NEAR(angle_of(by_default, "ri-rv"), weighted, 1e-12);
  const json unweighted = average_json({path, "--weights", "none", "--methods", "ri-rv"});
  EXPECT_EQ(unweighted.at("input").at("weighted"), false);
  EXPECT_TRUE(unweighted.at("input").at("weights_column").is_null());
  EXPECT_NEAR(angle_of(unweighted, "ri-rv"), plain, 1e-12);
  const RunResult table = run_rotavg({"average", path, "--methods", "ri-rv"});
  EXPECT_NE(table.out.find("weighted by column 'weight'"), std::string::npos) << table.out;
}

TEST(CliAverage, StandardInputGivesTheSameAnswer) {
  const std::string path = dataset("case1.csv");
  const json from_stdin = average_json({"-", "--methods", "ri-rv,rva"}, path);
  const json from_file = average_json({path, "--methods", "ri-rv,rva"});
  EXPECT_EQ(from_stdin.at("input").at("path"), "-");
  EXPECT_EQ(from_stdin.at("input").at("count"), from_file.at("input").at("count"));
  for (const char* id : {"ri-rv", "rva"})
    EXPECT_NEAR(angle_of(from_stdin, id), angle_of(from_file, id), 1e-14) << id;
}

// Spreadsheets on Windows write CRLF line ends and often a UTF-8 byte-order mark.
TEST(CliAverage, CrlfAndByteOrderMarkReadLikePlainText) {
  TempDir dir;
  const std::string body = "qw,qx,qy,qz\n1,0,0,0\n0.70710678118654757,0.70710678118654757,0,0\n";
  std::string crlf;
  for (char c : body) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const double want = angle_of(average_json({dir.write("plain.csv", body)}), "ri-rv");
  EXPECT_NEAR(want, kPi / 4, 1e-12);
  EXPECT_NEAR(angle_of(average_json({dir.write("crlf.csv", crlf)}), "ri-rv"), want, 1e-14);
  EXPECT_NEAR(angle_of(average_json({dir.write("bom.csv", "\xEF\xBB\xBF" + crlf)}), "ri-rv"), want,
              1e-14);
}

TEST(CliAverage, OtherLayoutsAndFormats) {
  TempDir dir;
  // Tab-separated rotation vectors with a header; whitespace-separated matrix without one.
  const json tsv = average_json({dir.write("r.tsv", "rx\try\trz\n0\t0\t0.2\n0\t0\t0.4\n")});
  EXPECT_EQ(tsv.at("input").at("format"), "rotvec");
  EXPECT_NEAR(angle_of(tsv, "ri-rv"), 0.3, 1e-12);
  const json ws = average_json({dir.write("m.txt", "1 0 0  0 1 0  0 0 1\n")});
  EXPECT_EQ(ws.at("input").at("format"), "matrix");
  EXPECT_NEAR(angle_of(ws, "eu-svd"), 0.0, 1e-12);
  // 4 columns without a header, with --format: axis-angle in degrees.
  const json aa = average_json(
      {dir.write("aa.csv", "0,0,1,30\n0,0,1,50\n"), "--format", "axis-angle", "--degrees"});
  EXPECT_NEAR(angle_of(aa, "ri-rv"), 40.0 * kPi / 180.0, 1e-12);
}

}  // namespace
}  // namespace rotavg::cli_test
