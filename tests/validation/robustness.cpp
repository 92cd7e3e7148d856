// Robustness of every method to outliers (issue 11), measured: seeded trials of n
// samples, a fraction of them replaced by rotations uniform on SO(3), the rest
// truth * exp(e), e ~ N(0, sigma^2 I) in the tangent space (sigma per axis, as the
// coverage program's spread). Per outlier fraction and method: the median error and
// the fraction of trials within 2 and 5 degrees of the truth.
//   robustness [--trials T] [--n N] [--noise-deg S] [--fractions 0,20,50,80] [--markdown]
//              [--check ID]
// --check: exit 1 unless method ID meets the goals of issue 11: with 50% outliers
// within 2 deg in >= 95% of trials, with 80% within 5 deg in >= 90% (fractions run).
#include <omp.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "rotavg/core/angles.hpp"
#include "rotavg/core/methods.hpp"
#include "tangent_noise.hpp"

namespace rotavg {
namespace {

struct Options {
  int trials = 200, n = 100;
  double noise_deg = 5;
  std::vector<int> fractions = {0, 20, 50, 80};  // percent of outliers
  bool markdown = false;
  std::string check;  // method id whose goals are asserted
};

struct Row {
  double median_deg = 0;
  double within2 = 0, within5 = 0;  // percent of trials
  int failed = 0;                   // trials where the method reported failed
};

// n samples about `truth`, the first round(fraction * n) of them uniform outliers.
RotationSet contaminated(test::NoiseSource& src, const Quat& truth, int n, double sigma,
                         int percent) {
  const int outliers = (percent * n + 50) / 100;
  RotationSet set = test::tangent_noise(src, truth, n - outliers, sigma * Mat3::Identity());
  for (int i = 0; i < outliers; ++i) set.rotations.push_back(src.rotation());
  return set;
}

std::vector<Row> run(const Options& o, const std::vector<std::string>& ids, int percent) {
  std::vector<std::vector<double>> errors(ids.size(), std::vector<double>(o.trials, 180.0));
  std::vector<std::vector<char>> failed(ids.size(), std::vector<char>(o.trials, 0));
#pragma omp parallel for schedule(dynamic)
  for (int t = 0; t < o.trials; ++t) {
    test::NoiseSource src(static_cast<std::uint64_t>(percent) * 1000003u + 17u * t + 5u);
    const Quat truth = src.rotation();
    const RotationSet set = contaminated(src, truth, o.n, to_radians(o.noise_deg), percent);
    const std::vector<MethodResult> results = average_all(ids, set);
    for (std::size_t m = 0; m < ids.size(); ++m) {
      if (results[m].status == Status::failed) {
        failed[m][t] = 1;  // counted as 180 deg off
        continue;
      }
      errors[m][t] = to_degrees(geodesic_distance(results[m].rotation, truth));
    }
  }
  std::vector<Row> rows(ids.size());
  for (std::size_t m = 0; m < ids.size(); ++m) {
    std::vector<double> e = errors[m];
    for (double x : e) {
      rows[m].within2 += x < 2 ? 100.0 / o.trials : 0;
      rows[m].within5 += x < 5 ? 100.0 / o.trials : 0;
    }
    std::sort(e.begin(), e.end());
    rows[m].median_deg =
        o.trials % 2 ? e[o.trials / 2] : 0.5 * (e[o.trials / 2 - 1] + e[o.trials / 2]);
    for (char f : failed[m]) rows[m].failed += f;
  }
  return rows;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto next = [&] { return validation::option_value("robustness", argc, argv, i); };
    if (a == "--trials") {
      o.trials = std::stoi(next());
    } else if (a == "--n") {
      o.n = std::stoi(next());
    } else if (a == "--noise-deg") {
      o.noise_deg = std::stod(next());
    } else if (a == "--fractions") {
      o.fractions = validation::parse_list<int>(next());
    } else if (a == "--markdown") {
      o.markdown = true;
    } else if (a == "--check") {
      o.check = next();
    } else {
      std::fprintf(stderr, "robustness: unknown option %s\n", a.c_str());
      std::exit(2);
    }
  }
  if (o.trials < 1 || o.n < 1) {
    std::fprintf(stderr, "robustness: --trials and --n must be positive\n");
    std::exit(2);
  }
  return o;
}

// The goals of issue 11 for a robust method; the number of goals missed.
int check_goals(const std::string& id, int percent, const Row& r) {
  const bool goal50 = percent == 50 && !(r.within2 >= 95);
  const bool goal80 = percent == 80 && !(r.within5 >= 90);
  if (goal50)
    std::fprintf(stderr, "robustness: %s with 50%% outliers within 2 deg in %.1f%% < 95%%\n",
                 id.c_str(), r.within2);
  if (goal80)
    std::fprintf(stderr, "robustness: %s with 80%% outliers within 5 deg in %.1f%% < 90%%\n",
                 id.c_str(), r.within5);
  return goal50 + goal80;
}

}  // namespace
}  // namespace rotavg

int main(int argc, char** argv) {
  using namespace rotavg;
  const Options o = parse(argc, argv);
  const std::vector<std::string> ids = parse_method_list("all");
  if (!o.check.empty() && !find_method(o.check)) {
    std::fprintf(stderr, "robustness: unknown method %s\n", o.check.c_str());
    return 2;
  }
  int missed = 0;
  for (int percent : o.fractions) {
    const std::vector<Row> rows = run(o, ids, percent);
    std::printf(o.markdown ? "\n**%d%% outliers** (n = %d, %d trials, %g deg noise)\n\n"
                           : "\n%d%% outliers (n = %d, %d trials, %g deg noise)\n",
                percent, o.n, o.trials, o.noise_deg);
    std::printf(o.markdown
                    ? "| method | median error/deg | within 2 deg | within 5 deg | failed |\n"
                      "|---|---:|---:|---:|---:|\n"
                    : "%-9s %16s %12s %12s %6s\n",
                "method", "median error/deg", "within 2 deg", "within 5 deg", "failed");
    for (std::size_t m = 0; m < ids.size(); ++m) {
      const Row& r = rows[m];
      std::printf(o.markdown ? "| %s | %.2f | %.1f%% | %.1f%% | %d |\n"
                             : "%-9s %16.2f %11.1f%% %11.1f%% %6d\n",
                  ids[m].c_str(), r.median_deg, r.within2, r.within5, r.failed);
      if (ids[m] == o.check) missed += check_goals(ids[m], percent, r);
    }
    std::fflush(stdout);
  }
  return missed > 0 ? 1 : 0;
}
