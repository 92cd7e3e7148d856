#include "methods/robust_scale.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "rotavg/core/angles.hpp"

namespace rotavg::detail {
namespace {

constexpr double kCoincident = 1e-15;  // radians: a residual that is rounding only

// sqrt(chi^2_3 quantile(p)), by bisection of the cdf as quantiles.cpp does.
double chi3_quantile(double p) {
  double lo = 0, hi = 100;
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (chi_square3_cdf(mid) < p ? lo : hi) = mid;
  }
  return std::sqrt(0.5 * (lo + hi));
}

// The kMinInlierFraction-quantile of chi_3 (0.7644).
const double kChi3AtFraction = chi3_quantile(kMinInlierFraction);

}  // namespace

const double kInlierCut = chi3_quantile(0.999);  // sqrt(16.266236) = 4.0331

double chi_square3_cdf(double x) {
  if (!(x > 0)) return 0;
  return std::erf(std::sqrt(x / 2)) - std::sqrt(2 * x / kPi) * std::exp(-x / 2);
}

double chi_square5_cdf(double x) {
  if (!(x > 0)) return 0;
  // P(chi^2_5 <= x) = P(chi^2_3 <= x) - (x/2)^(3/2) e^(-x/2) / Gamma(5/2), Gamma(5/2) = 3
  // sqrt(pi)/4.
  return chi_square3_cdf(x) - std::pow(x / 2, 1.5) * std::exp(-x / 2) * 4 / (3 * std::sqrt(kPi));
}

double weighted_quantile(std::vector<std::pair<double, double>> vw, double p) {
  if (vw.empty()) return 0;
  const double w0 = vw.front().second;
  const bool equal =
      std::all_of(vw.begin(), vw.end(), [&](const auto& e) { return e.second == w0; });
  if (equal) {
    // The sorted walk's sums depend on the count alone: find its stopping rank
    // with the same additions, then select that value without sorting.
    double total = 0;
    for (std::size_t i = 0; i < vw.size(); ++i) total += w0;
    double acc = 0;
    std::size_t k = 0;
    for (; k + 1 < vw.size(); ++k) {
      acc += w0;
      if (acc >= p * total) break;
    }
    std::nth_element(vw.begin(), vw.begin() + static_cast<std::ptrdiff_t>(k), vw.end());
    return vw[k].first;
  }
  std::sort(vw.begin(), vw.end());
  double total = 0;
  for (const auto& [v, w] : vw) total += w;
  double acc = 0;
  for (const auto& [v, w] : vw) {
    acc += w;
    if (acc >= p * total) return v;
  }
  return vw.back().first;
}

double core_radius(const std::vector<double>& residual, const std::vector<double>& weight) {
  std::vector<std::pair<double, double>> vw;
  vw.reserve(residual.size());
  for (std::size_t i = 0; i < residual.size(); ++i)
    if (weight[i] > 0 && residual[i] >= kCoincident) vw.emplace_back(residual[i], weight[i]);
  return weighted_quantile(std::move(vw), kMinInlierFraction);
}

double initial_scale(const std::vector<double>& residual, const std::vector<double>& weight) {
  return core_radius(residual, weight) / kChi3AtFraction;
}

double inlier_scale(const std::vector<double>& residual, const std::vector<double>& weight,
                    double cut) {
  double sum_w = 0, sum_sq = 0;
  for (std::size_t i = 0; i < residual.size(); ++i) {
    if (!(weight[i] > 0) || residual[i] > cut) continue;
    sum_w += weight[i];
    sum_sq += weight[i] * residual[i] * residual[i];
  }
  if (!(sum_w > 0)) return 0;
  const double c2 = kInlierCut * kInlierCut;
  const double truncation = chi_square5_cdf(c2) / chi_square3_cdf(c2);
  return std::sqrt(sum_sq / (3 * sum_w * truncation));
}

double robust_scale(const std::vector<double>& residual, const std::vector<double>& weight) {
  double sigma = initial_scale(residual, weight);
  std::vector<char> in(residual.size(), 0), previous;
  for (int round = 0; round < 100; ++round) {
    const double cut = std::min(kInlierCut * std::max(sigma, kScaleFloor), kPi);
    for (std::size_t i = 0; i < residual.size(); ++i) in[i] = weight[i] > 0 && residual[i] <= cut;
    if (in == previous) break;
    sigma = inlier_scale(residual, weight, cut);
    previous = in;
  }
  return std::max(sigma, kScaleFloor);
}

double mixture_log_likelihood(const std::vector<double>& residual,
                              const std::vector<double>& weight, const std::vector<char>& in,
                              double sigma) {
  double total = 0, inside = 0;
  for (std::size_t i = 0; i < residual.size(); ++i) {
    total += weight[i];
    if (in[i]) inside += weight[i];
  }
  if (!(total > 0) || !(inside > 0)) return -HUGE_VAL;
  const double share = inside / total, s = std::max(sigma, kScaleFloor);
  const double log_front = -1.5 * std::log(2 * kPi * s * s) + std::log(8 * kPi * kPi);
  double sum = 0;
  for (std::size_t i = 0; i < residual.size(); ++i) {
    if (!(weight[i] > 0)) continue;
    const double r = residual[i], half = 0.5 * r;
    const double jacobian = half < 1e-8 ? 0.0 : 2 * std::log(half / std::sin(half));
    const double core = std::log(share) + log_front - r * r / (2 * s * s) + jacobian;
    const double rest = share < 1 ? std::log1p(-share) : -HUGE_VAL;  // uniform: density 1
    const double top = std::max(core, rest);
    sum += weight[i] * (top + std::log(std::exp(core - top) + std::exp(rest - top)));
  }
  return sum / total;
}

}  // namespace rotavg::detail
