// Quantiles of the chi-square (2 and 3 degrees of freedom) and normal laws,
// from their closed-form distribution functions.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>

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

// Regularized incomplete beta I_x(a, b) by its continued fraction (DLMF 8.17.22),
// evaluated by the modified Lentz method; the symmetry I_x(a,b) = 1 - I_1-x(b,a)
// where the fraction converges slowly.
double incomplete_beta(double x, double a, double b) {
  if (x <= 0) return 0;
  if (x >= 1) return 1;
  if (x > (a + 1) / (a + b + 2)) return 1 - incomplete_beta(1 - x, b, a);
  const double log_front =
      a * std::log(x) + b * std::log1p(-x) - std::lgamma(a) - std::lgamma(b) + std::lgamma(a + b);
  constexpr double tiny = 1e-300;
  double f = tiny, c = f, d = 0;
  for (int j = 0; j <= 400; ++j) {
    double term;  // d_0 = 1, d_2m+1 and d_2m of DLMF 8.17.22
    const int m = j / 2;
    if (j == 0) {
      term = 1;
    } else if (j % 2 == 1) {
      term = -(a + m) * (a + b + m) * x / ((a + 2 * m) * (a + 2 * m + 1));
    } else {
      term = m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m));
    }
    d = 1 + term * d;
    d = std::abs(d) < tiny ? 1 / tiny : 1 / d;
    c = 1 + term / c;
    if (std::abs(c) < tiny) c = tiny;
    f *= c * d;
    if (j > 0 && std::abs(c * d - 1) < 1e-15) break;
  }
  return std::exp(log_front) / a * f;
}

// The last few quantiles asked on this thread, by their exact arguments: a
// table of many small groups (--group-by) asks the same (level, dim, n) once
// per group and method, and each costs a bisection of up to 200 incomplete
// betas. A hit returns the very value computed, so no bit changes.
class QuantileMemo {
 public:
  template <class Compute>
  double get(int kind, double p, int dim, double n, Compute compute) {
    for (const Entry& e : entries_)
      if (e.used && e.kind == kind && e.p == p && e.dim == dim && e.n == n) return e.value;
    Entry& e = entries_[next_++ % entries_.size()];
    e = {true, kind, p, dim, n, compute()};
    return e.value;
  }

 private:
  struct Entry {
    bool used = false;
    int kind = 0;
    double p = 0;
    int dim = 0;
    double n = 0;
    double value = 0;
  };
  std::array<Entry, 16> entries_{};
  std::size_t next_ = 0;
};

QuantileMemo& memo() {
  thread_local QuantileMemo m;
  return m;
}

double hotelling_quantile_uncached(double p, int dim, double n) {
  // T^2 = dim (n - 1) / (n - dim) F(dim, n - dim) (Hotelling 1931); P(F <= f) = I_x(d1/2, d2/2)
  // with x = d1 f / (d1 f + d2) (Abramowitz & Stegun 26.6.2).
  const double d1 = dim, d2 = n - dim;
  const auto cdf = [&](double f) {
    return incomplete_beta(d1 * f / (d1 * f + d2), d1 / 2, d2 / 2);
  };
  return d1 * (n - 1) / d2 * invert(cdf, p, 0.0, 1e7);
}

double hotelling_upper_quantile_uncached(double tail, int dim, double n) {
  // P(F > f) = I_x(d2/2, d1/2) with x = d2 / (d2 + d1 f) (Abramowitz & Stegun 26.6.2): the
  // survival side, accurate for tails far below the rounding of 1 - tail.
  const double d1 = dim, d2 = n - dim;
  const auto cdf = [&](double f) { return -incomplete_beta(d2 / (d2 + d1 * f), d2 / 2, d1 / 2); };
  return d1 * (n - 1) / d2 * invert(cdf, -tail, 0.0, 1e12);
}

}  // namespace

double hotelling_quantile(double p, int dim, double n) {
  return memo().get(0, p, dim, n, [&] { return hotelling_quantile_uncached(p, dim, n); });
}

double hotelling_upper_quantile(double tail, int dim, double n) {
  return memo().get(1, tail, dim, n,
                    [&] { return hotelling_upper_quantile_uncached(tail, dim, n); });
}

double chi_square3_upper_quantile(double tail) {
  // P(chi2_3 > x) = erfc(sqrt(x/2)) + sqrt(2x/pi) exp(-x/2) (Abramowitz & Stegun 26.4.4).
  const auto cdf = [](double x) {
    return -(std::erfc(std::sqrt(x / 2)) + std::sqrt(2 * x / kPi) * std::exp(-x / 2));
  };
  return invert(cdf, -tail, 0.0, 2000.0);
}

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
