// 10^5 rows: the binary finishes and answers (no timing assertions), for well-spread data and
// for a degenerate set where half the methods must fail gracefully.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "run_rotavg.hpp"

namespace rotavg::cli_test {
namespace {

using nlohmann::json;

constexpr int kRows = 100000;

void expect_all_methods_answer(const std::string& path) {
  const RunResult r = run_rotavg({"average", path, "--json"});
  ASSERT_EQ(r.signal, 0) << "crashed";
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json doc = json::parse(r.out);
  EXPECT_EQ(doc.at("input").at("count"), kRows);
  EXPECT_EQ(doc.at("methods").size(), 8u);
}

TEST(CliLarge, HundredThousandNoisyRotations) {
  TempDir dir;
  std::mt19937_64 gen(3);
  std::normal_distribution<double> noise(0.0, 0.3);
  std::ostringstream csv;
  csv.precision(17);
  csv << "rx,ry,rz\n";
  for (int i = 0; i < kRows; ++i)
    csv << 0.5 + noise(gen) << ',' << -0.2 + noise(gen) << ',' << 0.1 + noise(gen) << '\n';
  expect_all_methods_answer(dir.write("noisy.csv", csv.str()));
}

// Identity and the three half-turns in turn: the mean matrix is 0, Eu-* cannot answer.
TEST(CliLarge, HundredThousandDegenerateRotations) {
  TempDir dir;
  std::string csv = "qw,qx,qy,qz\n";
  const char* rows[] = {"1,0,0,0\n", "0,1,0,0\n", "0,0,1,0\n", "0,0,0,1\n"};
  for (int i = 0; i < kRows; ++i) csv += rows[i % 4];
  expect_all_methods_answer(dir.write("degenerate.csv", csv));
}

}  // namespace
}  // namespace rotavg::cli_test
