// Coverage of the confidence regions (issue 11), measured: seeded trials of
// known truth under isotropic Gaussian, anisotropic Gaussian and heavy-tailed
// (Student t, 4 dof) tangent noise, for n samples and a spread (the largest
// standard deviation, degrees), counting how often each method's nominal
// region holds the truth.
//   coverage [--trials T] [--bootstrap-trials T] [--replicates B] [--ns 10,30]
//            [--bootstrap-ns 10,30] [--spreads 1,10] [--noises iso,aniso,heavy] [--markdown]
//            [--check LOW HIGH] [--check-bootstrap LOW HIGH]
// --check: exit 1 unless every asymptotic coverage where the method's assumptions hold
// (Gaussian noise, n >= 30, spread <= 10 degrees (rva: 1)) is within
// [LOW, HIGH] percent; --check-bootstrap: the same for the bootstrap regions.
#include <omp.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "rotavg/core/angles.hpp"
#include "rotavg/core/confidence.hpp"
#include "tangent_noise.hpp"

namespace rotavg {
namespace {

const std::vector<std::string> kMethods = {"eu-svd", "eu-pd", "ri-m",  "ri-rv",
                                           "qaa",    "rva",   "ri-l1", "ri-trim"};

struct Cell {
  std::string noise;  // iso, aniso, heavy
  int n;
  double spread_deg;
};

struct Options {
  int trials = 1000, bootstrap_trials = 0, replicates = 200;
  std::vector<int> ns = {10, 30, 100, 1000};
  std::vector<int> bootstrap_ns;  // empty: those of ns
  std::vector<double> spreads = {1, 10, 40};
  std::vector<std::string> noises = {"iso", "aniso", "heavy"};
  bool markdown = false;
  bool check = false, check_bootstrap = false;
  double low = 0, high = 100, bootstrap_low = 0, bootstrap_high = 100;
};

// Whether the truth lies in the region: sum_k (d_k . e / a_k)^2 <= 1, e = log(est^-1 truth).
bool holds(const Confidence& c, const Quat& estimate, const Quat& truth) {
  const Vec3 e = rotvec_from_quat(estimate.conjugate() * truth);
  double sum = 0;
  for (int k = 0; k < 3; ++k) {
    const double x = c.directions.col(k).dot(e) / c.semi_axes(k);
    sum += x * x;
  }
  return sum <= 1;
}

RotationSet simulate(const Cell& cell, test::NoiseSource& src, const Quat& truth) {
  const double s = to_radians(cell.spread_deg);
  if (cell.noise == "aniso") {  // standard deviations s, s/2, s/5 along random axes
    const Mat3 axes = matrix_from_quat(src.rotation());
    return test::tangent_noise(src, truth, cell.n, axes * Vec3(s, s / 2, s / 5).asDiagonal());
  }
  return test::tangent_noise(src, truth, cell.n, s * Mat3::Identity(),
                             cell.noise == "heavy" ? 4 : 0);
}

// Percent of trials whose region holds the truth, per method; -1: no region in any trial.
// `missing` counts the trials without a region.
std::vector<double> coverage(const Cell& cell, int trials, const ConfidenceOptions& conf,
                             std::vector<int>& missing) {
  std::vector<int> hits(kMethods.size(), 0), regions(kMethods.size(), 0);
  const std::uint64_t cell_seed = static_cast<std::uint64_t>(cell.n) * 1000003u +
                                  static_cast<std::uint64_t>(cell.spread_deg * 1000) * 7919u +
                                  std::hash<std::string>{}(cell.noise) % 9973u;
#pragma omp parallel for schedule(dynamic)
  for (int t = 0; t < trials; ++t) {
    test::NoiseSource src(cell_seed * 1000033u + static_cast<std::uint64_t>(t));
    const Quat truth = src.rotation();
    const RotationSet set = simulate(cell, src, truth);
    ConfidenceOptions options = conf;
    options.seed = static_cast<std::uint64_t>(t) + 1;
    std::vector<MethodResult> results = average_all(kMethods, set);
    add_confidence(results, set, options);
    for (std::size_t m = 0; m < kMethods.size(); ++m) {
      if (!results[m].confidence) continue;
      const bool in = holds(*results[m].confidence, results[m].rotation, truth);
#pragma omp atomic
      regions[m] += 1;
      if (in) {
#pragma omp atomic
        hits[m] += 1;
      }
    }
  }
  std::vector<double> out(kMethods.size());
  missing.assign(kMethods.size(), 0);
  for (std::size_t m = 0; m < kMethods.size(); ++m) {
    missing[m] = trials - regions[m];
    out[m] = regions[m] > 0 ? 100.0 * hits[m] / regions[m] : -1;
  }
  return out;
}

// Where the methods' assumptions hold: Gaussian noise, n >= 30, spread <= 10 degrees
// (rva's rotation-vector mean is biased by the curvature: only 1 degree).
bool assumptions_hold(const Cell& cell, const std::string& method) {
  return cell.noise != "heavy" && cell.n >= 30 && cell.spread_deg <= (method == "rva" ? 1 : 10);
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto next = [&] { return validation::option_value("coverage", argc, argv, i); };
    if (a == "--trials")
      o.trials = std::stoi(next());
    else if (a == "--bootstrap-trials")
      o.bootstrap_trials = std::stoi(next());
    else if (a == "--replicates")
      o.replicates = std::stoi(next());
    else if (a == "--ns")
      o.ns = validation::parse_list<int>(next());
    else if (a == "--bootstrap-ns")
      o.bootstrap_ns = validation::parse_list<int>(next());
    else if (a == "--spreads")
      o.spreads = validation::parse_list<double>(next());
    else if (a == "--noises")
      o.noises = validation::parse_list<std::string>(next());
    else if (a == "--markdown")
      o.markdown = true;
    else if (a == "--check") {
      o.check = true;
      o.low = std::stod(next());
      o.high = std::stod(next());
    } else if (a == "--check-bootstrap") {
      o.check_bootstrap = true;
      o.bootstrap_low = std::stod(next());
      o.bootstrap_high = std::stod(next());
    } else {
      std::fprintf(stderr, "coverage: unknown option %s\n", a.c_str());
      std::exit(2);
    }
  }
  if (o.bootstrap_ns.empty()) o.bootstrap_ns = o.ns;
  return o;
}

std::string cell_text(double percent, int missing) {
  char text[32];
  if (percent < 0) return "-";
  std::snprintf(text, sizeof text, missing > 0 ? "%.1f (%d none)" : "%.1f", percent, missing);
  return text;
}

}  // namespace
}  // namespace rotavg

int main(int argc, char** argv) {
  using namespace rotavg;
  const Options o = parse(argc, argv);
  std::printf(o.markdown ? "| noise | n | spread/deg | kind |" : "%-6s %5s %6s %-10s", "noise", "n",
              "spread", "kind");
  for (const std::string& m : kMethods) std::printf(o.markdown ? " %s |" : " %14s", m.c_str());
  std::printf("\n");
  if (o.markdown) {
    std::printf("|---|---:|---:|---|");
    for (std::size_t m = 0; m < kMethods.size(); ++m) std::printf("---:|");
    std::printf("\n");
  }
  int outside = 0;
  for (const std::string& noise : o.noises)
    for (int n : o.ns)
      for (double spread : o.spreads) {
        const Cell cell{noise, n, spread};
        for (int kind = 0; kind < 2; ++kind) {
          ConfidenceOptions conf;
          int trials = o.trials;
          bool check = o.check;
          double low = o.low, high = o.high;
          if (kind == 1) {
            conf.kind = ConfidenceKind::bootstrap;
            conf.replicates = o.replicates;
            trials = o.bootstrap_trials;
            bool listed = false;
            for (int b : o.bootstrap_ns) listed = listed || b == n;
            if (!listed) trials = 0;
            check = o.check_bootstrap;
            low = o.bootstrap_low;
            high = o.bootstrap_high;
          }
          if (trials <= 0) continue;
          std::vector<int> missing;
          const std::vector<double> c = coverage(cell, trials, conf, missing);
          char label[32];
          std::snprintf(label, sizeof label, "%s", kind ? "bootstrap" : "asymptotic");
          if (o.markdown)
            std::printf("| %s | %d | %g | %s |", noise.c_str(), n, spread, label);
          else
            std::printf("%-6s %5d %6g %-10s", noise.c_str(), n, spread, label);
          for (std::size_t m = 0; m < kMethods.size(); ++m) {
            const std::string text = cell_text(c[m], missing[m]);
            std::printf(o.markdown ? " %s |" : " %14s", text.c_str());
            if (check && assumptions_hold(cell, kMethods[m]) && !(c[m] >= low && c[m] <= high)) {
              ++outside;
              std::fprintf(stderr, "coverage: %s %s n=%d spread=%g %s: %.1f%% outside [%g, %g]\n",
                           kMethods[m].c_str(), label, n, spread, noise.c_str(), c[m], low, high);
            }
          }
          std::printf("\n");
          std::fflush(stdout);
        }
      }
  return outside > 0 ? 1 : 0;
}
