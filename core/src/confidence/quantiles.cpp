// Quantiles of the chi-square (2 and 3 degrees of freedom) and normal laws,
// from their closed-form distribution functions.
#include <algorithm>
#include <cmath>

#include "confidence/confidence_impl.hpp"
#include "rotavg/core/angles.hpp"

namespace rotavg::detail {
namespace {

// The x in [lo, hi] with cdf(x) = p, by bisection (cdf increasing).
template <class Cdf>
double invert(Cdf cdf, double p, double lo, double hi) {
  for (int i = 0; i < 200 && hi - lo > 1e-15 * (1 + hi); ++i) {
    const double mid = 0.5 * (lo + hi);
    (cdf(mid) < p ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

double chi_square3_quantile(double p) {
  // P(chi2_3 <= x) = erf(sqrt(x/2)) - sqrt(2x/pi) exp(-x/2) (Abramowitz & Stegun 26.4.4).
  const auto cdf = [](double x) {
    return std::erf(std::sqrt(x / 2)) - std::sqrt(2 * x / kPi) * std::exp(-x / 2);
  };
  return invert(cdf, p, 0.0, 200.0);
}

double chi_square2_quantile(double p) { return -2.0 * std::log1p(-p); }  // P = 1 - exp(-x/2)

double normal_quantile(double p) {
  const auto cdf = [](double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); };
  return invert(cdf, p, -40.0, 40.0);
}

double effective_sample_count(const RotationSet& set) {
  if (!set.weighted()) return static_cast<double>(set.size());
  double largest = 0;
  for (double w : set.weights) largest = std::max(largest, w);
  double sum = 0, sum_sq = 0;  // weights scaled by the largest: no overflow
  for (double w : set.weights) {
    sum += w / largest;
    sum_sq += (w / largest) * (w / largest);
  }
  return sum * sum / sum_sq;
}

}  // namespace rotavg::detail
