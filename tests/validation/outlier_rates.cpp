// Outlier flags (issue 29), measured: the share of seeded clean sets that get any flag at
// all (the family-wise level), by shape and size, and the share of planted outliers found,
// for rotavg's test (outliers.hpp) and for Best & Fisher's discordancy (1986) as the R
// package `rotations` computes it (discord(type = "extrinsic"): H_i against F(3, 3(n - 2))),
// here with the Sidak level over n as well so that both are family-wise.
//   outlier_rates [--trials T] [--ns 30,100,...] [--shapes iso,aniso,swing,cone,hinge]
//                 [--level A] [--markdown] [--check]
// --check: exit 1 unless every clean rate is at most the level plus two binomial standard
// errors and every planted outlier rate (30-90 degrees) is at least 95%.
#include <omp.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "command_line.hpp"
#include "confidence/confidence_impl.hpp"
#include "rotavg/core/angles.hpp"
#include "rotavg/core/outliers.hpp"
#include "tangent_noise.hpp"

namespace rotavg {
namespace {

struct Options {
  int trials = 200;
  std::vector<int> ns = {30, 100, 1000, 10000, 100000, 1000000};
  std::vector<std::string> shapes = {"iso", "aniso", "swing", "cone", "hinge"};
  double level = 0.01;
  bool markdown = false, check = false;
};

// A clean set of a shape about `truth`: iso 5 deg; aniso 10/2/0.5 deg; swing: +-30 deg
// about an axis (sinusoidal: the arcsine law of a pendulum) with 0.2 deg noise; cone: an
// axis 10 deg off z turning about z, 20 deg about it, 0.3 deg noise; hinge: the swing with
// no noise at all (the degenerate rule).
RotationSet clean(const std::string& shape, int n, test::NoiseSource& src, const Quat& truth) {
  const double d = kPi / 180;
  if (shape == "iso") return test::tangent_noise(src, truth, n, 5 * d * Mat3::Identity());
  if (shape == "aniso")
    return test::tangent_noise(src, truth, n, Vec3(10 * d, 2 * d, 0.5 * d).asDiagonal());
  RotationSet s;
  const Vec3 axis = Vec3(0.3, -0.9, 0.2).normalized();
  for (int i = 0; i < n; ++i) {
    const double phase = 2 * kPi * src.uniform();
    Vec3 v;
    if (shape == "cone") {
      const double tilt = 10 * d;
      v = 20 * d *
          Vec3(std::sin(tilt) * std::cos(phase), std::sin(tilt) * std::sin(phase), std::cos(tilt));
      v += 0.3 * d * src.normal3();
    } else {
      v = 30 * d * std::sin(phase) * axis;
      if (shape == "swing") v += 0.2 * d * src.normal3();
    }
    s.rotations.push_back(truth * quat_from_rotvec(v));
  }
  return s;
}

// Best & Fisher's H_i for sign-aligned unit quaternions (a direction on S^3): R the
// resultant length of all, R_i that without sample i, H_i = (n - 2)(1 + R_i - R) / (n - 1 -
// R_i); flagged above the Sidak-corrected F(3, 3(n - 2)) point.
std::vector<char> best_fisher(const RotationSet& set, double level) {
  const std::size_t n = set.size();
  Eigen::Matrix4d scatter = Eigen::Matrix4d::Zero();
  for (const Quat& q : set.rotations) scatter += q.coeffs() * q.coeffs().transpose();
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> eig(scatter);
  const Eigen::Vector4d mean = eig.eigenvectors().col(3);
  std::vector<Eigen::Vector4d> q(n);
  Eigen::Vector4d sum = Eigen::Vector4d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    q[i] = set.rotations[i].coeffs();
    if (q[i].dot(mean) < 0) q[i] = -q[i];
    sum += q[i];
  }
  const double r = sum.norm(), dn = double(n);
  const double tail = -std::expm1(std::log1p(-level) / dn);
  // F(3, 3(n-2)) from Hotelling: T^2(p, m) = p (m - 1)/(m - p) F(p, m - p) with m - p = 3(n-2).
  const double m = 3 * (dn - 2) + 3;
  const double f = detail::hotelling_upper_quantile(tail, 3, m) * (m - 3) / (3 * (m - 1));
  std::vector<char> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const double ri = (sum - q[i]).norm();
    out[i] = (dn - 2) * (1 + ri - r) / (dn - 1 - ri) > f;
  }
  return out;
}

struct Rate {
  long hits = 0, total = 0;
  void add(long h, long t) {
#pragma omp atomic
    hits += h;
#pragma omp atomic
    total += t;
  }
  double percent() const { return total ? 100.0 * hits / total : 0; }
};

int trials_for(int n, int trials) {
  return n >= 1000000 ? std::max(10, trials / 20) : n >= 100000 ? std::max(20, trials / 5) : trials;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto next = [&] { return validation::option_value("outlier_rates", argc, argv, i); };
    if (a == "--trials")
      o.trials = std::stoi(next());
    else if (a == "--ns")
      o.ns = validation::parse_list<int>(next());
    else if (a == "--shapes")
      o.shapes = validation::parse_list<std::string>(next());
    else if (a == "--level")
      o.level = std::stod(next());
    else if (a == "--markdown")
      o.markdown = true;
    else if (a == "--check")
      o.check = true;
    else {
      std::fprintf(stderr, "outlier_rates: unknown option %s\n", a.c_str());
      std::exit(2);
    }
  }
  return o;
}

}  // namespace
}  // namespace rotavg

int main(int argc, char** argv) {
  using namespace rotavg;
  const Options o = parse(argc, argv);
  bool ok = true;
  const char* row = o.markdown ? "| %s | %s | %s | %s |\n" : "%-28s %-8s %-22s %-22s\n";
  std::printf("Clean sets with any flag (level %g)\n", o.level);
  std::printf(row, "set", "n", "rotavg", "Best-Fisher");
  if (o.markdown) std::printf("|---|---|---|---|\n");
  for (const std::string& shape : o.shapes) {
    for (int n : o.ns) {
      const int trials = trials_for(n, o.trials);
      Rate ours, bf;
#pragma omp parallel for schedule(dynamic)
      for (int t = 0; t < trials; ++t) {
        test::NoiseSource src(7919u * n + 104729u * t + shape.size());
        const Quat truth = src.rotation();
        const RotationSet set = clean(shape, n, src, truth);
        const OutlierFlags f = flag_outliers(set, o.level);
        ours.add(f.count > 0, 1);
        long any = 0;
        for (char c : best_fisher(set, o.level)) any += c;
        bf.add(any > 0, 1);
      }
      const double se = std::sqrt(o.level * (1 - o.level) / trials);
      if (ours.percent() > 100 * (o.level + 2 * se)) ok = false;
      char a[64], b[64];
      std::snprintf(a, sizeof a, "%.1f%% (%ld of %ld)", ours.percent(), ours.hits, ours.total);
      std::snprintf(b, sizeof b, "%.1f%% (%ld of %ld)", bf.percent(), bf.hits, bf.total);
      std::printf(row, shape.c_str(), std::to_string(n).c_str(), a, b);
      std::fflush(stdout);
    }
  }
  // Planted outliers: a 3 deg isotropic cloud, a share of it replaced by rotations at 30-90
  // deg (random axes); and for n <= 100, 5% at a Mahalanobis distance d (3d deg) in a random
  // direction: 5 sigma along each axis (d = 5 sqrt 3), the chi^2_3 distance of a two-sided
  // 5-sigma tail (d = 5.64), and d = 5 and 6 (below what a family-wise cut allows at n = 30:
  // tools/outlier-power.py).
  std::printf("\nPlanted outliers found (and clean samples of those sets flagged)\n");
  std::printf(row, "outliers", "n", "rotavg", "Best-Fisher");
  if (o.markdown) std::printf("|---|---|---|---|\n");
  struct Plant {
    double share, low_deg, high_deg;
    const char* sigma;  // the row's name for a distance in sigma, else null
    bool goal;          // --check wants 95% found
  };
  const double per_axis = 3 * 5 * std::sqrt(3.0), chi_tail = 3 * 5.6402;
  const std::vector<Plant> plants = {{0.01, 30, 90, nullptr, true},
                                     {0.05, 30, 90, nullptr, true},
                                     {0.10, 30, 90, nullptr, true},
                                     {0.20, 30, 90, nullptr, true},
                                     {0.05, per_axis, per_axis, "5 sigma per axis (d 8.66)", true},
                                     {0.05, chi_tail, chi_tail, "5 sigma chi2 tail (d 5.64)", false},
                                     {0.05, 15, 15, "d 5", false},
                                     {0.05, 18, 18, "d 6", false}};
  for (const Plant& p : plants) {
    for (int n : o.ns) {
      if (n > 100000) continue;
      if (p.sigma && n > 100) continue;
      const int trials = trials_for(n, o.trials);
      Rate ours, bf, ours_clean;
#pragma omp parallel for schedule(dynamic)
      for (int t = 0; t < trials; ++t) {
        test::NoiseSource src(31u * n + 7u * t + int(p.share * 1000) + int(p.low_deg));
        const Quat truth = src.rotation();
        const int k = std::max(1, int(std::lround(p.share * n)));
        RotationSet set = test::tangent_noise(src, truth, n - k, 3 * kPi / 180 * Mat3::Identity());
        for (int i = 0; i < k; ++i) {
          const double angle = to_radians(p.low_deg + (p.high_deg - p.low_deg) * src.uniform());
          set.rotations.push_back(truth * quat_from_rotvec(angle * src.normal3().normalized()));
        }
        const OutlierFlags f = flag_outliers(set, o.level);
        const std::vector<char> h = best_fisher(set, o.level);
        long found = 0, found_bf = 0, wrong = 0;
        for (int i = 0; i < n; ++i) (i >= n - k ? found : wrong) += f.flagged[i];
        for (int i = n - k; i < n; ++i) found_bf += h[i];
        ours.add(found, k);
        bf.add(found_bf, k);
        ours_clean.add(wrong, n - k);
      }
      if (p.goal && ours.percent() < 95) ok = false;
      char name[64], a[96], b[64];
      std::snprintf(name, sizeof name, "%g%% at %g-%g deg", 100 * p.share, p.low_deg, p.high_deg);
      if (p.sigma) std::snprintf(name, sizeof name, "%g%% at %s", 100 * p.share, p.sigma);
      std::snprintf(a, sizeof a, "%.1f%% (clean flagged %.2f%%)", ours.percent(),
                    ours_clean.percent());
      std::snprintf(b, sizeof b, "%.1f%%", bf.percent());
      std::printf(row, name, std::to_string(n).c_str(), a, b);
      std::fflush(stdout);
    }
  }
  if (o.check && !ok) {
    std::printf("outlier_rates: a goal is not met\n");
    return 1;
  }
  return 0;
}
