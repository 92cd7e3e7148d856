// The 2-D plots: the envelope against brute force, snapshots against their
// baselines, vector output with text as text, bad series refused.
#include "rotavg/render/plot.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>

#include "plot_cases.hpp"
#include "plot_envelope.hpp"
#include "rotavg/render/image_compare.hpp"
#include "snapshot_check.hpp"
#include "svg_check.hpp"
#include "test_support/read_file.hpp"

namespace rotavg::render {
namespace {

namespace fs = std::filesystem;

std::string fresh_dir(const std::string& name) {
  const std::string dir = std::string(ROTAVG_SNAPSHOT_OUTPUT_DIR) + "/plot-" + name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

std::string slurp(const std::string& path) { return rotavg::test_support::read_file(path); }

// Brute force: for each column, every sample checked against the column's
// edges, computed on their own.
void expect_envelope_is_brute_force(const std::vector<double>& x, const std::vector<double>& y,
                                    const std::vector<std::uint8_t>& sel, double x0, double x1,
                                    int columns) {
  const detail::SelectionEnvelopes e = detail::column_envelopes(x, y, sel, x0, x1, columns);
  for (const bool want : {true, false}) {
    if (!want && sel.empty()) {
      EXPECT_TRUE(e.excluded.count.empty());
      continue;
    }
    const detail::Envelope& env = want ? e.selected : e.excluded;
    ASSERT_EQ(env.count.size(), std::size_t(columns));
    for (int c = 0; c < columns; ++c) {
      const double a = x0 + (x1 - x0) * c / columns, b = x0 + (x1 - x0) * (c + 1) / columns;
      double lo = std::numeric_limits<double>::infinity(), hi = -lo;
      std::uint32_t count = 0;
      std::size_t first = 0, last = 0;
      for (std::size_t i = 0; i < x.size(); ++i) {
        const bool in = x[i] >= a && (x[i] < b || (c == columns - 1 && x[i] <= x1));
        if (!in || !std::isfinite(y[i]) || (!sel.empty() && bool(sel[i]) != want)) continue;
        lo = std::min(lo, y[i]);
        hi = std::max(hi, y[i]);
        if (count++ == 0) first = i;
        last = i;
      }
      ASSERT_EQ(env.count[std::size_t(c)], count) << "column " << c;
      if (count == 0) continue;
      EXPECT_EQ(env.first[std::size_t(c)], first);
      EXPECT_EQ(env.last[std::size_t(c)], last);
      EXPECT_EQ(env.first_y[std::size_t(c)], y[first]);
      EXPECT_EQ(env.last_y[std::size_t(c)], y[last]);
      EXPECT_EQ(env.lo[std::size_t(c)], lo) << "column " << c;
      EXPECT_EQ(env.hi[std::size_t(c)], hi) << "column " << c;
    }
  }
}

TEST(PlotEnvelope, IsThePerColumnMinAndMaxOfBruteForce) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (const int columns : {1, 7, 640, 1513}) {
    std::vector<double> x, y;
    std::vector<std::uint8_t> sel;
    for (int i = 0; i < 20000; ++i) {
      // Away from the column edges, where brute force and the envelope's
      // arithmetic could round a sample into different columns.
      const double cell = std::floor(u(rng) * columns);
      x.push_back(-3 + 10 * (cell + 0.05 + 0.9 * u(rng)) / columns);
      y.push_back(std::normal_distribution<double>(0, 5)(rng));
      sel.push_back(u(rng) < 0.7);
    }
    x.push_back(-3);  // both ends
    y.push_back(99);
    sel.push_back(1);
    x.push_back(7);
    y.push_back(-99);
    sel.push_back(0);
    SCOPED_TRACE(columns);
    expect_envelope_is_brute_force(x, y, sel, -3, 7, columns);
    expect_envelope_is_brute_force(x, y, {}, -3, 7, columns);
  }
}

TEST(PlotEnvelope, LeavesOutNonFiniteAndOutOfRangeSamples) {
  const double nan = std::nan("");
  const std::vector<double> x{0, 0.5, nan, 1, 2, -1};
  const std::vector<double> y{1, nan, 5, 3, 9, 9};
  const auto e = detail::column_envelopes(x, y, {}, 0, 1, 2);
  EXPECT_EQ(e.selected.count, (std::vector<std::uint32_t>{1, 1}));
  EXPECT_EQ(e.selected.lo[0], 1);
  EXPECT_EQ(e.selected.hi[1], 3);
}

// Snapshots, at the reference size of a figure (800 x 500) and at twice it,
// where fonts and lines grow with the figure.
struct PlotCase {
  std::string name;
  PlotSeries (*series)();
  int width = 800, height = 500;
};
const std::vector<PlotCase>& plot_cases() {
  static const std::vector<PlotCase> cases{
      {"plot-pendulum", [] { return testing::pendulum_series(false); }},
      {"plot-pendulum-positive", [] { return testing::pendulum_series(true); }},
      {"plot-million-envelope", [] { return testing::large_series(1000000, true); }},
      {"plot-small-markers", [] { return testing::small_series(); }},
      {"plot-pendulum-positive-1600x1000", [] { return testing::pendulum_series(true); }, 1600,
       1000},
  };
  return cases;
}

class PlotSnapshot : public ::testing::TestWithParam<std::string> {};

TEST_P(PlotSnapshot, MatchesBaseline) {
  const auto& c = *std::find_if(plot_cases().begin(), plot_cases().end(),
                                [&](const PlotCase& p) { return p.name == GetParam(); });
  PlotOptions o;
  o.width = c.width;
  o.height = c.height;
  const Image image = render_plot(c.series(), o);
  EXPECT_TRUE(
      testing::matches_baseline(c.name, image, ROTAVG_BASELINE_DIR, ROTAVG_SNAPSHOT_OUTPUT_DIR));
}

std::vector<std::string> plot_case_names() {
  std::vector<std::string> n;
  for (const auto& c : plot_cases()) n.push_back(c.name);
  return n;
}

INSTANTIATE_TEST_SUITE_P(Baselines, PlotSnapshot, ::testing::ValuesIn(plot_case_names()),
                         [](const auto& info) {
                           std::string s = info.param;
                           std::replace(s.begin(), s.end(), '-', '_');
                           return s;
                         });

// The envelope keeps an isolated extreme: a single spike among 10^6 samples
// reaches above every other sample, so some pixel of its colour is that high.
TEST(Plot, EnvelopeShowsASingleSampleSpike) {
  PlotSeries s = testing::large_series(1000000, false);
  PlotSeries flat = s;
  for (std::size_t k = 1; k <= 5; ++k) flat.y[k * s.y.size() / 6] = 0;  // no spikes
  flat.y[500000] = 80;                                                  // one, above the rest
  PlotOptions o;
  o.width = 800;
  o.height = 500;
  const Image im = render_plot(flat, o);
  // The topmost blue pixel is near the top of the plot area (y range padded 4%).
  int top = im.height;
  for (int row = 0; row < im.height && top == im.height; ++row)
    for (int col = 0; col < im.width; ++col) {
      const unsigned char* p = &im.rgb[(std::size_t(row) * im.width + col) * 3];
      if (p[0] < 60 && p[1] > 80 && p[1] < 150 && p[2] > 140) {
        top = row;
        break;
      }
    }
  EXPECT_LT(top, 60);
}

TEST(Plot, SvgAndPdfHaveTheAxisTitlesAsText) {
  const std::string dir = fresh_dir("vector");
  PlotSeries s = testing::pendulum_series(true);
  PlotOptions o;
  o.width = 800;
  o.height = 500;
  export_plot(s, FigureFormat::svg, o, dir + "/p.svg");
  const std::string svg = slurp(dir + "/p.svg");
  EXPECT_TRUE(render_test::well_formed_xml(svg));
  EXPECT_NE(svg.find("time (s)"), std::string::npos);
  EXPECT_NE(svg.find("angle about the hinge axis (°)"), std::string::npos);
  EXPECT_NE(svg.find("<polyline"), std::string::npos);
  export_plot(s, FigureFormat::pdf, o, dir + "/p.pdf");
  const std::string pdf = slurp(dir + "/p.pdf");
  EXPECT_EQ(pdf.rfind("%PDF", 0), 0u);
  EXPECT_NE(pdf.find("(time (s)) Tj"), std::string::npos);
  EXPECT_NE(pdf.find(" l\n"), std::string::npos);  // line segments
  export_plot(s, FigureFormat::png, o, dir + "/p.png");
  EXPECT_EQ(read_png(dir + "/p.png").width, 800);
}

TEST(Plot, BadSeriesAndSizesAreRefusedAndNothingIsWritten) {
  const std::string dir = fresh_dir("bad");
  PlotSeries s;
  s.x = {1, 2};
  s.y = {1};
  EXPECT_THROW(render_plot(s), std::invalid_argument);
  s.y = {std::nan(""), 1.0 / 0.0};
  EXPECT_THROW(render_plot(s), std::invalid_argument);
  s.y = {1, 2};
  s.selected = {1};
  EXPECT_THROW(render_plot(s), std::invalid_argument);
  s.selected.clear();
  PlotOptions tiny;
  tiny.width = 10;
  EXPECT_THROW(export_plot(s, FigureFormat::png, tiny, dir + "/p.png"), std::invalid_argument);
  s.y = {1};
  EXPECT_THROW(export_plot(s, FigureFormat::svg, PlotOptions{}, dir + "/p.svg"),
               std::invalid_argument);
  EXPECT_TRUE(fs::is_empty(dir));
  // One sample, or all equal: a plot still, around the value.
  s.x = {3};
  EXPECT_EQ(render_plot(s).width, PlotOptions{}.width);
}

}  // namespace
}  // namespace rotavg::render
