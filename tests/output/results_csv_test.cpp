// The CSV of Export Results (rotavg::results_csv_text): parsed back, each row
// says what its MethodResult holds (angles in degrees where the header says
// so, the canonical quaternion, residuals in degrees), a failed method has no
// numbers, and a message with commas and quotes survives. write_results_file
// picks CSV or JSON by the extension.
#include "rotavg/core/results_csv.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "rotavg/core/angles.hpp"
#include "rotavg/core/generators.hpp"
#include "rotavg/core/results_json.hpp"
#include "rotavg/core/rotation.hpp"
#include "test_support/read_file.hpp"
#include "test_support/temp_dir.hpp"

namespace rotavg {
namespace {

// RFC 4180 records: fields split at commas, "..." quoted with "" for a quote.
std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows(1, std::vector<std::string>(1));
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        rows.back().back() += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        rows.back().back() += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      rows.back().emplace_back();
    } else if (c == '\n') {
      rows.emplace_back(1);
    } else {
      rows.back().back() += c;
    }
  }
  EXPECT_FALSE(quoted);
  EXPECT_EQ(rows.back(), std::vector<std::string>(1));  // the text ends with a newline
  rows.pop_back();
  return rows;
}

using Row = std::map<std::string, std::string>;

std::vector<Row> rows_by_header(const std::string& text) {
  const auto records = parse_csv(text);
  EXPECT_FALSE(records.empty());
  std::vector<Row> out;
  for (std::size_t r = 1; r < records.size(); ++r) {
    EXPECT_EQ(records[r].size(), records[0].size()) << "row " << r;
    Row row;
    for (std::size_t k = 0; k < records[0].size() && k < records[r].size(); ++k)
      row[records[0][k]] = records[r][k];
    out.push_back(row);
  }
  return out;
}

double number(const Row& row, const std::string& key) {
  const auto it = row.find(key);
  EXPECT_NE(it, row.end()) << key;
  if (it == row.end()) return 0.0;
  char* end = nullptr;
  const double v = std::strtod(it->second.c_str(), &end);
  EXPECT_EQ(*end, '\0') << key << " = '" << it->second << "'";
  return v;
}

TEST(ResultsCsv, EachRowIsItsMethodResult) {
  const std::vector<MethodResult> results = average_all(parse_method_list("all"), generate_case3());
  const std::vector<Row> rows = rows_by_header(results_csv_text(results));
  ASSERT_EQ(rows.size(), results.size());
  for (std::size_t i = 0; i < results.size(); ++i) {
    const MethodResult& m = results[i];
    const Row& row = rows[i];
    SCOPED_TRACE(m.id);
    EXPECT_EQ(row.at("id"), m.id);
    EXPECT_EQ(row.at("status"), to_string(m.status));
    EXPECT_EQ(row.at("message"), m.message);
    EXPECT_EQ(number(row, "iterations"), m.iterations);
    EXPECT_EQ(number(row, "time_ms"), m.time_ms);  // %.17g reads back exactly
    if (m.status == Status::failed) {
      for (const char* k : {"angle_rad", "angle_deg", "axis_x", "quat_w", "residual_rms_deg"})
        EXPECT_EQ(row.at(k), "") << k;
      continue;
    }
    const AxisAngle aa = axis_angle_from_quat(m.rotation);
    EXPECT_EQ(number(row, "angle_rad"), aa.angle);
    EXPECT_NEAR(number(row, "angle_deg"), aa.angle * kDegPerRad, 1e-12);
    const Vec3 axis(number(row, "axis_x"), number(row, "axis_y"), number(row, "axis_z"));
    EXPECT_EQ(axis, aa.axis);
    const Vec3 rv(number(row, "rotvec_x"), number(row, "rotvec_y"), number(row, "rotvec_z"));
    EXPECT_LE((rv - aa.angle * aa.axis).norm(), 1e-12);
    const Quat q(number(row, "quat_w"), number(row, "quat_x"), number(row, "quat_y"),
                 number(row, "quat_z"));
    EXPECT_GE(q.w(), 0.0);
    EXPECT_EQ(q.coeffs(), canonical(m.rotation).coeffs());
    EXPECT_NEAR(number(row, "residual_rms_deg"), m.residual.rms * kDegPerRad, 1e-12);
    EXPECT_NEAR(number(row, "residual_median_deg"), m.residual.median * kDegPerRad, 1e-12);
    EXPECT_NEAR(number(row, "residual_max_deg"), m.residual.max * kDegPerRad, 1e-12);
  }
}

TEST(ResultsCsv, FailedMethodHasNoNumbersAndMessagesAreQuoted) {
  MethodResult failed;
  failed.id = "eu-pd";
  failed.status = Status::failed;
  failed.message = "det <= 0, \"no\" rotation, see Eq. 3";
  failed.iterations = 0;
  failed.time_ms = 0.25;
  MethodResult ok;
  ok.id = "rva";
  ok.status = Status::ok;
  ok.rotation = quat_from_rotvec(Vec3(0.0, 0.0, -0.5));  // w > 0 already
  ok.residual = {0.1, 0.05, 0.2};
  ok.iterations = 1;
  const std::vector<Row> rows = rows_by_header(results_csv_text({failed, ok}));
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].at("message"), failed.message);
  EXPECT_EQ(rows[0].at("angle_deg"), "");
  EXPECT_EQ(rows[0].at("residual_max_deg"), "");
  EXPECT_EQ(number(rows[0], "time_ms"), 0.25);
  EXPECT_NEAR(number(rows[1], "angle_deg"), 0.5 * kDegPerRad, 1e-12);
  EXPECT_NEAR(number(rows[1], "axis_z"), -1.0, 1e-15);
  EXPECT_NEAR(number(rows[1], "residual_rms_deg"), 0.1 * kDegPerRad, 1e-12);
  EXPECT_NEAR(number(rows[1], "residual_median_deg"), 0.05 * kDegPerRad, 1e-12);
}

TEST(ResultsCsv, WriteResultsFileChoosesByExtension) {
  io::ReadResult input;
  input.set = generate_case3();
  input.path = "case3.csv";
  input.format = "quat-wxyz";
  const std::vector<MethodResult> results = average_all(parse_method_list("all"), input.set);
  const test_support::TempDir tmp("results-csv");
  const std::filesystem::path& dir = tmp.path();
  const auto slurp = [](const std::filesystem::path& p) { return test_support::read_file(p); };
  write_results_file((dir / "r.CSV").string(), input, results);
  EXPECT_EQ(slurp(dir / "r.CSV"), results_csv_text(results));
  write_results_file((dir / "r.json").string(), input, results);
  const InputSummary summary = input_summary(input);
  EXPECT_EQ(nlohmann::json::parse(slurp(dir / "r.json")), results_to_json(summary, results));
  write_results_file((dir / "csv").string(), input, results);  // no extension: JSON
  EXPECT_TRUE(nlohmann::json::parse(slurp(dir / "csv")).is_object());
}

}  // namespace
}  // namespace rotavg
