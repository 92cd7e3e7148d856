// Bootstrap regions (Efron & Tibshirani 1993, Ch. 13, percentile method):
// each replicate draws n samples uniformly with replacement, each keeping its
// weight, and reruns the method from the estimate. Replicate b has its own generator
// seeded by splitmix64 of (seed, b) and its own slot: the same bits for any thread count.
#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <random>
#include <sstream>

#include "confidence/confidence_impl.hpp"
#include "methods/method_impl.hpp"

namespace rotavg::detail {
namespace {

// Steele, Lea & Flood 2014 (splitmix64): a well-mixed 64-bit seed per replicate.
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

// A uniform index in [0, n) by rejection (std::uniform_int_distribution is not the
// same on every standard library): no bias.
std::size_t uniform_index(std::mt19937_64& gen, std::uint64_t n) {
  const std::uint64_t rest = (std::uint64_t{0} - n) % n;  // 2^64 mod n: the draws to reject
  std::uint64_t x;
  do x = gen();
  while (x > ~std::uint64_t{0} - rest);
  return static_cast<std::size_t>(x % n);
}

RotationSet resample(const RotationSet& set, std::uint64_t seed, std::uint64_t replicate) {
  std::mt19937_64 gen(splitmix64(seed ^ splitmix64(replicate)));
  RotationSet out;
  out.rotations.resize(set.size());
  if (set.weighted()) out.weights.resize(set.size());
  for (std::size_t k = 0; k < set.size(); ++k) {
    const std::size_t i = uniform_index(gen, set.size());
    out.rotations[k] = set.rotations[i];
    if (set.weighted()) out.weights[k] = set.weights[i];
  }
  return out;
}

// The p-quantile of `values` (sorted in place): the ceil(p m)-th smallest.
double order_statistic(std::vector<double>& values, double p) {
  std::sort(values.begin(), values.end());
  const double rank = std::ceil(p * static_cast<double>(values.size()));
  const std::size_t k = static_cast<std::size_t>(std::max(1.0, rank)) - 1;
  return values[std::min(k, values.size() - 1)];
}

struct Replicate {
  bool ok = false;
  Quat rotation = Quat::Identity();
};

}  // namespace

ConfidenceOutcome bootstrap_region(std::string_view id, const RotationSet& set,
                                   const Quat& estimate, const ConfidenceOptions& options,
                                   const SolverOptions& solver) {
  SolverOptions inner = solver;
  inner.residuals = false;
  // Each replicate's iterations start at the estimate (the warm start of
  // Salibian-Barrera & Zamar 2002's fast robust bootstrap): ri-trim skips its
  // search over all samples, and ri-l1 takes a few steps where it would take many
  // from rva; an answer that is not certified global is still searched for.
  inner.start = estimate;
  const long long count = options.replicates;
  std::vector<Replicate> reps(static_cast<std::size_t>(count));
  // Resampling an empty-weight set can draw only zero weights: that replicate fails.
#pragma omp parallel for schedule(dynamic)
  for (long long b = 0; b < count; ++b) {
    // Cancelled: the rest are skipped (failed), and analyse() throws Cancelled.
    if (solver.cancel != nullptr && solver.cancel->load(std::memory_order_relaxed)) continue;
    const RotationSet sample = resample(set, options.seed, static_cast<std::uint64_t>(b));
    try {
      const MethodResult r = average(id, sample, inner);
      reps[static_cast<std::size_t>(b)] = {r.status == Status::ok, r.rotation};
    } catch (const std::invalid_argument&) {
      reps[static_cast<std::size_t>(b)] = {};
    }
  }
  std::vector<Vec3> errors;  // log(estimate^-1 q_b), in the tangent space at the estimate
  std::vector<double> angles, axis_angles;
  const AxisAngle at = axis_angle_from_quat(estimate);
  for (const Replicate& r : reps) {
    if (!r.ok) continue;
    errors.push_back(relative_log(relative(estimate, r.rotation)));
    const AxisAngle aa = axis_angle_from_quat(r.rotation);
    angles.push_back(aa.angle);
    axis_angles.push_back(std::acos(std::clamp(aa.axis.dot(at.axis), -1.0, 1.0)));
  }
  const std::size_t failed = reps.size() - errors.size();
  if (failed * 10 > reps.size() || errors.size() < 2) {
    std::ostringstream msg;
    msg << failed << " of " << reps.size() << " bootstrap replicates did not give an ok result";
    return {std::nullopt, msg.str()};
  }
  Mat3 cov = Mat3::Zero();  // about the estimate: the spread and the bias of the replicates
  for (const Vec3& e : errors) cov += e * e.transpose();
  cov /= static_cast<double>(errors.size());
  const Eigen::LDLT<Mat3> ldlt(cov);
  if (!(cov.trace() > 0) || ldlt.info() != Eigen::Success || !(ldlt.vectorD().minCoeff() > 0))
    return {std::nullopt, "the bootstrap replicates do not spread in three dimensions"};
  std::vector<double> distances;  // e^T C^-1 e: the region holds `level` of the replicates
  for (const Vec3& e : errors) distances.push_back(e.dot(ldlt.solve(e)));
  Confidence region;
  region.level = options.level;
  region.kind = ConfidenceKind::bootstrap;
  region.replicates = static_cast<int>(errors.size());
  region.seed = options.seed;
  region.effective_n = effective_sample_count(set);
  region.covariance = cov;
  fill_ellipsoid(cov, order_statistic(distances, options.level), region);
  region.axis_cone = order_statistic(axis_angles, options.level);
  region.angle_low = order_statistic(angles, 0.5 * (1 - options.level));
  region.angle_high = order_statistic(angles, 0.5 * (1 + options.level));
  return {region, ""};
}

}  // namespace rotavg::detail
