// A request written down as arguments and read back is the same request
// (request::to_arguments / from_arguments over random requests), and every
// entry of every option table can say its value and take it back.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "rotavg/core/methods.hpp"
#include "rotavg/core/request/analysis_request.hpp"

namespace rotavg::request {
namespace {

std::string pick(std::mt19937_64& rng, const std::vector<std::string>& from) {
  return from[std::uniform_int_distribution<std::size_t>(0, from.size() - 1)(rng)];
}

bool coin(std::mt19937_64& rng) { return std::uniform_int_distribution<int>(0, 1)(rng) == 1; }

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.17g", v);
  return text;
}

// Any text a column or marker name may be: spaces, commas, a leading dash.
std::string name(std::mt19937_64& rng) {
  return pick(rng, {"weight", "w 2", "-odd", "3", "col,umn", "Ü", "x_y"});
}

AnalysisRequest random_request(std::mt19937_64& rng) {
  AnalysisRequest r;
  r.path = pick(rng, {"data.csv", "-", "dir with space/q.npy", "--odd.csv"});
  if (r.path == "--odd.csv") r.path = "./--odd.csv";  // a path that starts with "--" is an option
  if (coin(rng)) r.read.format = pick(rng, io::supported_formats());
  r.read.degrees = coin(rng);
  if (coin(rng)) r.read.weights_column = name(rng);
  if (coin(rng)) r.read.label_column = name(rng);
  if (coin(rng)) r.read.time_column = name(rng);
  if (coin(rng)) r.read.variable = name(rng);
  r.read.orthonormalize = coin(rng);
  if (coin(rng)) r.read.markers = "M1,M2,M3";
  if (coin(rng)) r.read.reference = "first";
  std::uniform_int_distribution<int> row(0, 5000);
  std::uniform_real_distribution<double> unit(1e-6, 1 - 1e-6);
  SelectionRequest& s = r.selection;
  if (coin(rng)) {
    const int a = row(rng);
    s.rows = pick(rng, {std::to_string(a) + ":" + std::to_string(a + 1 + row(rng)),
                        std::to_string(a) + ":", ":" + std::to_string(a + 1)});
  }
  if (coin(rng)) s.time = number(unit(rng)) + ":" + number(1 + unit(rng) * 100);
  if (coin(rng)) {
    s.angle_about = pick(rng, {"0,1,0", "1,-2,0.5", "ri-rv", "eu-svd"});
    (coin(rng) ? s.positive : s.negative) = true;
  }
  s.invert = coin(rng);
  s.exclude_outliers = coin(rng);
  if (coin(rng)) s.outlier_level = unit(rng);
  if (coin(rng)) s.exclude_rows = pick(rng, {"3", "3,17,20:25", "0:10,40:"});
  if (coin(rng)) {
    const std::vector<std::string> ids = parse_method_list("all");
    r.methods.methods =
        pick(rng, {"all", "none", ids.front(), ids.front() + "," + ids.back(), "all,hinge-axis"});
  }
  if (coin(rng)) r.methods.max_iterations = 1 + row(rng);
  if (coin(rng)) {
    r.confidence.level = unit(rng);
    if (coin(rng)) r.confidence.bootstrap = 1 + row(rng);
    if (coin(rng)) r.confidence.seed = rng();
  }
  return r;
}

void expect_same(const AnalysisRequest& a, const AnalysisRequest& b) {
  EXPECT_EQ(a.path, b.path);
  EXPECT_EQ(a.read.format, b.read.format);
  EXPECT_EQ(a.read.degrees, b.read.degrees);
  EXPECT_EQ(a.read.weights_column, b.read.weights_column);
  EXPECT_EQ(a.read.label_column, b.read.label_column);
  EXPECT_EQ(a.read.time_column, b.read.time_column);
  EXPECT_EQ(a.read.variable, b.read.variable);
  EXPECT_EQ(a.read.orthonormalize, b.read.orthonormalize);
  EXPECT_EQ(a.read.markers, b.read.markers);
  EXPECT_EQ(a.read.reference, b.read.reference);
  const SelectionRequest &s = a.selection, &t = b.selection;
  EXPECT_EQ(s.rows, t.rows);
  EXPECT_EQ(s.time, t.time);
  EXPECT_EQ(s.angle_about, t.angle_about);
  EXPECT_EQ(s.positive, t.positive);
  EXPECT_EQ(s.negative, t.negative);
  EXPECT_EQ(s.invert, t.invert);
  EXPECT_EQ(s.exclude_outliers, t.exclude_outliers);
  EXPECT_EQ(s.outlier_level, t.outlier_level);  // bit for bit: %.17g
  EXPECT_EQ(s.exclude_rows, t.exclude_rows);
  EXPECT_EQ(a.methods.methods, b.methods.methods);
  EXPECT_EQ(a.methods.max_iterations, b.methods.max_iterations);
  EXPECT_EQ(a.confidence.level, b.confidence.level);
  EXPECT_EQ(a.confidence.bootstrap, b.confidence.bootstrap);
  EXPECT_EQ(a.confidence.seed, b.confidence.seed);
}

TEST(RequestArguments, PrintedAndParsedBackIsTheSameRequest) {
  for (std::uint64_t seed = 1; seed <= 500; ++seed) {
    std::mt19937_64 rng(seed);
    const AnalysisRequest r = random_request(rng);
    const std::vector<std::string> args = to_arguments(r);
    const AnalysisRequest back = from_arguments(args);
    SCOPED_TRACE("seed " + std::to_string(seed));
    expect_same(r, back);
    EXPECT_EQ(to_arguments(back), args);
    if (::testing::Test::HasFailure()) break;
  }
}

TEST(RequestArguments, TheDefaultRequestIsItsPathAlone) {
  AnalysisRequest r;
  r.path = "x.csv";
  EXPECT_EQ(to_arguments(r), std::vector<std::string>{"x.csv"});
}

// Each table's keys and flags are unique across the tables: one option, one name.
TEST(RequestArguments, KeysAndFlagsAreUnique) {
  std::vector<std::string> keys, flags;
  const auto add = [&](const auto& table) {
    for (const auto& e : table) {
      keys.push_back(e.key);
      flags.push_back(e.flag);
      EXPECT_FALSE(e.help.empty()) << e.flag;
      EXPECT_EQ(e.flag.rfind("--", 0), 0u) << e.flag;
    }
  };
  add(read_option_table());
  add(selection_option_table());
  add(methods_option_table());
  add(confidence_option_table());
  for (auto* list : {&keys, &flags}) {
    std::sort(list->begin(), list->end());
    EXPECT_EQ(std::adjacent_find(list->begin(), list->end()), list->end());
  }
}

// A value a table refuses names its flag, and the request is left as it was.
TEST(RequestArguments, RefusalsNameTheFlag) {
  const std::vector<std::vector<std::string>> bad = {
      {"x", "--format", "quaternion"}, {"x", "--rows", "5:2"},
      {"x", "--outlier-level", "1"},   {"x", "--seed", "-1"},
      {"x", "--methods", "nope"},      {"x", "--max-iterations", "0"},
      {"x", "--confidence", "1.5"},    {"x", "--marker-reference", "median"},
      {"x", "--bootstrap", "1e3"},     {"x", "--time", "a:b"},
  };
  for (const auto& args : bad) {
    try {
      from_arguments(args);
      ADD_FAILURE() << args[1] << " " << args[2] << " was taken";
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()).rfind(args[1], 0), 0u) << e.what();
    }
  }
  EXPECT_THROW(from_arguments({"x", "--no-such-option"}), std::invalid_argument);
  EXPECT_THROW(from_arguments({"x", "y"}), std::invalid_argument);  // two paths
}

TEST(RequestArguments, TheSelectionKeepingAMaskExcludesTheOthers) {
  const SelectionRequest s = selection_keeping({true, false, true, false, false, false, true});
  EXPECT_EQ(s.exclude_rows, "1,3:6");
  EXPECT_EQ(selection_text(s), "--exclude-rows 1,3:6");
}

}  // namespace
}  // namespace rotavg::request
