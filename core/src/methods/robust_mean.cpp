// ri-trim: a robust geodesic mean in the manner of TLUD (Lee & Civera, "Robust
// Single Rotation Averaging Revisited", 2023): every sample is a candidate start and
// the one with the tightest core wins; then the inliers about it and their geodesic
// L2 mean, alternated until the inlier set repeats. Where TLUD takes a fixed
// threshold, this one estimates the inlier scale sigma (robust_scale.hpp) and
// rejects residuals beyond kInlierCut * sigma (the 99.9% point of sigma * chi_3).
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <optional>
#include <sstream>

#include "methods/riemannian_common.hpp"
#include "methods/robust_scale.hpp"
#include "rotavg/core/angles.hpp"

namespace rotavg::detail {
namespace {

constexpr std::size_t kMaxCandidates = 256;  // starts scored
constexpr std::size_t kMaxScoring = 2048;    // samples each start is scored against
constexpr int kMaxRounds = 50;               // inlier-set updates
// Larger sets settle on this many samples (those of the smallest keys) first, then
// on all of them from there: one or two passes over all instead of several.
constexpr std::size_t kSettleSample = 16384;

// A key of the rotation itself (not of its index, sign or weight): subsets chosen by
// it are the same for any sample order and quaternion signs (splitmix64 of the bits).
std::uint64_t rotation_key(const Quat& q) {
  const Quat c = canonical(q);
  std::uint64_t h = 0x9E3779B97F4A7C15ull;
  for (int k = 0; k < 4; ++k) {
    const double v = c.coeffs()[k] + 0.0;  // -0 and +0 alike
    std::uint64_t bits;
    std::memcpy(&bits, &v, sizeof bits);
    h ^= bits + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
    h ^= h >> 30, h *= 0xBF58476D1CE4E5B9ull, h ^= h >> 27, h *= 0x94D049BB133111EBull,
        h ^= h >> 31;
  }
  return h;
}

// Indices of the samples of positive weight ordered by key, and the first
// `limit` of them (those of the smallest keys) in index order.
struct KeyOrder {
  std::vector<std::pair<std::uint64_t, std::size_t>> keyed;  // the smallest keys, sorted
  bool all = false;                                          // every sample is in `keyed`

  KeyOrder(const RotationSet& set, std::size_t limit) {
    for (std::size_t i = 0; i < set.size(); ++i)
      if (set.weight(i) > 0) keyed.emplace_back(rotation_key(set.rotations[i]), i);
    all = keyed.size() <= limit;
    if (!all) {
      std::nth_element(keyed.begin(), keyed.begin() + limit, keyed.end());
      keyed.resize(limit);
    }
    std::sort(keyed.begin(), keyed.end());
  }
  // With the same result as a KeyOrder of `limit` (<= the size it was made with).
  std::vector<std::size_t> first(std::size_t limit) const {
    std::vector<std::size_t> out;
    const std::size_t k = std::min(limit, keyed.size());
    for (std::size_t j = 0; j < k; ++j) out.push_back(keyed[j].second);
    std::sort(out.begin(), out.end());
    return out;
  }
};

// The candidate with the least core_radius among the scoring samples (the
// least-quantile criterion of Rousseeuw 1984, over the samples as TLUD's starts);
// ties to the lexicographically least canonical quaternion.
// `order` holds at least kMaxScoring samples (or all).
Quat consensus_start(const RotationSet& set, const KeyOrder& order, const SolverOptions& options) {
  // The candidates are the scoring samples of the smallest keys: one hashing pass.
  const std::vector<std::size_t> candidates = order.first(kMaxCandidates);
  const std::vector<std::size_t> scoring = order.first(kMaxScoring);
  std::vector<double> score(candidates.size(), 0.0);
  const long long count = static_cast<long long>(candidates.size());
#pragma omp parallel for schedule(dynamic, 8) if (count * scoring.size() > 100000)
  for (long long c = 0; c < count; ++c) {
    if (cancelled(options)) continue;
    const Quat& q = set.rotations[candidates[c]];
    std::vector<double> d, w;
    d.reserve(scoring.size()), w.reserve(scoring.size());
    for (std::size_t i : scoring) {
      // The kernels' atan2 (within 2 ulp of libm's, a third of its time here).
      d.push_back(relative(q, set.rotations[i]).angle);
      w.push_back(set.weight(i));
    }
    score[c] = core_radius(d, w);
  }
  std::size_t best = 0;
  const auto less = [&](std::size_t a, std::size_t b) {
    if (score[a] != score[b]) return score[a] < score[b];
    const Quat qa = canonical(set.rotations[candidates[a]]);
    const Quat qb = canonical(set.rotations[candidates[b]]);
    return std::lexicographical_compare(qa.coeffs().data(), qa.coeffs().data() + 4,
                                        qb.coeffs().data(), qb.coeffs().data() + 4);
  };
  for (std::size_t c = 1; c < candidates.size(); ++c)
    if (less(c, best)) best = c;
  return set.rotations[candidates[best]];
}

std::vector<double> weights_of(const RotationSet& set) {
  std::vector<double> w(set.size());
  for (std::size_t i = 0; i < set.size(); ++i) w[i] = set.weight(i);
  return w;
}

// The samples flagged in `in`, into `out` (its buffers reused from round to round).
void select(const RotationSet& set, const std::vector<char>& in, RotationSet& out) {
  out.rotations.clear(), out.weights.clear();
  const auto count = static_cast<std::size_t>(std::count(in.begin(), in.end(), 1));
  out.rotations.reserve(count);
  if (set.weighted()) out.weights.reserve(count);
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (!in[i]) continue;
    out.rotations.push_back(set.rotations[i]);
    if (set.weighted()) out.weights.push_back(set.weights[i]);  // unweighted: the fast kernels
  }
}

RotationSet pick(const RotationSet& set, const std::vector<std::size_t>& rows) {
  RotationSet out;
  out.rotations.reserve(rows.size());
  for (std::size_t i : rows) {
    out.rotations.push_back(set.rotations[i]);
    if (set.weighted()) out.weights.push_back(set.weights[i]);
  }
  return out;
}

std::string percent(double part, double whole) {
  std::ostringstream s;
  s.precision(3);
  s << 100 * part / whole << "%";
  return s.str();
}

// A fixed point of the alternation: the inlier set within kInlierCut sigma of the
// mean, the mean of those inliers and sigma from their residuals.
struct FixedPoint {
  RawResult inner;  // ri-rv on the inliers
  std::vector<char> in;
  std::vector<double> residual;  // to inner.rotation
  double sigma = 0, cut = 0;
  int rounds = 0;
  bool settled = false;
};

FixedPoint settle(const RotationSet& set, const std::vector<double>& weight, const Quat& start,
                  double sigma, const SolverOptions& options) {
  FixedPoint f;
  f.inner.rotation = start;
  f.residual = residual_angles(set, start);
  f.sigma = sigma;
  f.in.assign(set.size(), 0);
  std::vector<char> previous;
  RotationSet inliers;
  for (; f.rounds <= kMaxRounds; ++f.rounds) {
    if (cancelled(options)) {
      f.inner = {Status::failed, "cancelled", {}, Quat::Identity(), std::nullopt, f.rounds};
      return f;
    }
    f.cut = std::min(kInlierCut * std::max(f.sigma, kScaleFloor), kPi);
    for (std::size_t i = 0; i < set.size(); ++i) f.in[i] = weight[i] > 0 && f.residual[i] <= f.cut;
    f.settled = f.in == previous;  // then inner is the mean of this inlier set
    if (f.settled || f.rounds == kMaxRounds) break;
    select(set, f.in, inliers);
    // The geodesic L2 mean of the inliers (Eq. 14), from the last one: a few passes.
    f.inner = ri_rv_from(inliers, f.inner.rotation, options);
    if (f.inner.status == Status::failed) {
      f.inner.message = "the mean of the inliers failed: " + f.inner.message;
      return f;
    }
    f.residual = residual_angles(set, f.inner.rotation);
    f.sigma = inlier_scale(f.residual, weight, f.cut);
    previous = f.in;
  }
  return f;
}

// From a fixed point, the alternation restarted at twice its sigma: a small clean set
// can settle on a chance sub-cluster. The larger fixed point is kept when the
// Gaussian-core-plus-uniform model explains the samples better (robust_scale.hpp).
FixedPoint grown(const RotationSet& set, const std::vector<double>& weight, FixedPoint f,
                 const SolverOptions& options) {
  for (int attempt = 0; attempt < 8 && f.settled && f.cut < kPi; ++attempt) {
    // A Gaussian core leaves 0.1% beyond the cut: a second look only when more is rejected.
    double total = 0, rejected = 0;
    for (std::size_t i = 0; i < set.size(); ++i) {
      total += weight[i];
      if (!f.in[i]) rejected += weight[i];
    }
    if (!(rejected > 0.01 * total)) break;
    // A gate of one pass: the samples within twice the cut about the same mean, with
    // their sigma, must already explain the data better.
    std::vector<char> wider(set.size());
    const double wide_cut = std::min(2 * f.cut, kPi);
    for (std::size_t i = 0; i < set.size(); ++i)
      wider[i] = weight[i] > 0 && f.residual[i] <= wide_cut;
    if (wider == f.in) break;
    const double here = mixture_log_likelihood(f.residual, weight, f.in, f.sigma);
    if (!(mixture_log_likelihood(f.residual, weight, wider,
                                 inlier_scale(f.residual, weight, wide_cut)) > here))
      break;
    FixedPoint g = settle(set, weight, f.inner.rotation, 2 * f.sigma, options);
    if (g.inner.status == Status::failed) return g;
    g.rounds += f.rounds;
    if (!g.settled || g.in == f.in ||
        !(mixture_log_likelihood(g.residual, weight, g.in, g.sigma) > here))
      break;
    f = std::move(g);
  }
  return f;
}

}  // namespace

RawResult ri_trim(const RotationSet& set, const SolverOptions& options, SharedWork&) {
  const std::vector<double> weight = weights_of(set);
  // The key order serves the start's search and the large-set sample only.
  std::optional<KeyOrder> order;
  if (!options.start || set.size() > kSettleSample)
    order.emplace(set, std::max(kSettleSample, kMaxScoring));
  Quat start = options.start ? *options.start : consensus_start(set, *order, options);
  if (cancelled(options))
    return {Status::failed, "cancelled", {}, Quat::Identity(), std::nullopt, 0};
  std::optional<double> sigma;
  int sample_rounds = 0;
  if (order && !order->all) {  // a large set: its fixed point on the sample first
    const RotationSet sample = pick(set, order->first(kSettleSample));
    const std::vector<double> w = weights_of(sample);
    FixedPoint s =
        settle(sample, w, start, initial_scale(residual_angles(sample, start), w), options);
    if (s.inner.status != Status::failed) s = grown(sample, w, std::move(s), options);
    if (cancelled(options))
      return {Status::failed, "cancelled", {}, Quat::Identity(), std::nullopt, 0};
    if (s.inner.status != Status::failed && s.settled) {
      start = s.inner.rotation, sigma = s.sigma, sample_rounds = s.rounds;
    }
  }
  if (!sigma) {
    const std::vector<double> r = residual_angles(set, start);
    // A given start is near the answer: its consistent scale (no solve needed)
    // picks the inliers of the first round as the last will. A searched start is
    // a sample, its scale from the core alone.
    sigma = options.start ? robust_scale(r, weight) : initial_scale(r, weight);
  }
  FixedPoint f = settle(set, weight, start, *sigma, options);
  f.rounds += sample_rounds;
  if (f.inner.status != Status::failed) f = grown(set, weight, std::move(f), options);
  if (f.inner.status == Status::failed) return f.inner;
  double total = 0, kept = 0;
  std::size_t kept_count = 0, count = 0;
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (!(weight[i] > 0)) continue;
    total += weight[i], ++count;
    if (f.in[i]) kept += weight[i], ++kept_count;
  }
  RawResult out = f.inner;
  out.iterations = f.rounds;
  std::ostringstream note;
  note.precision(4);
  note << kept_count << " of " << count << " samples (" << percent(kept, total)
       << " of the weight) within " << to_degrees(f.cut) << " deg (" << kInlierCut
       << " sigma, sigma " << to_degrees(std::max(f.sigma, kScaleFloor)) << " deg)";
  if (!f.settled) {
    out.status = Status::not_converged;
    out.message = "the inlier set did not settle in " + std::to_string(kMaxRounds) +
                  " rounds; last: " + note.str();
    return out;
  }
  if (out.status == Status::ok) {
    out.message = note.str() + (f.inner.message.empty() ? "" : "; their mean: " + f.inner.message);
  } else {
    out.message = "the mean of the inliers: " + f.inner.message + "; " + note.str();
  }
  if (kept < 0.5 * total) {
    out.warnings.insert(out.warnings.begin(),
                        "more than half the weight (" + percent(total - kept, total) +
                            ") is rejected as outliers: the robust mean rests on a minority of "
                            "the samples");
  }
  return out;
}

}  // namespace rotavg::detail
