// Entry point: validates the input, runs and times one method, adds residuals.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "methods/method_impl.hpp"
#include "methods/parallel_sum.hpp"

namespace rotavg {
namespace {

// Throws for an empty set or bad weights; returns the largest weight (1 when
// unweighted).
double validate(const RotationSet& set) {
  if (set.rotations.empty()) throw std::invalid_argument("no rotations to average");
  if (!set.weighted()) return 1.0;
  if (set.weights.size() != set.rotations.size()) {
    std::ostringstream msg;
    msg << set.weights.size() << " weights for " << set.rotations.size() << " rotations";
    throw std::invalid_argument(msg.str());
  }
  double largest = 0;
  for (std::size_t i = 0; i < set.weights.size(); ++i) {
    const double w = set.weights[i];
    if (!std::isfinite(w) || w < 0) {
      std::ostringstream msg;
      msg << "weight of sample " << i + 1 << " is " << w << ": weights must be finite and >= 0";
      throw std::invalid_argument(msg.str());
    }
    largest = std::max(largest, w);
  }
  if (!(largest > 0)) throw std::invalid_argument("all weights are zero");
  return largest;
}

// Every mean is invariant to the scale of the weights, but their sums (and
// sums of their squares) are not safe near the ends of the double range. A
// set whose largest weight is outside [2^-kSafeExponent, 2^kSafeExponent] is
// averaged with its weights scaled by a power of two so the largest is in
// [0.5, 1): power-of-two scaling is exact, so the result has the same bits as
// for weights in range. A positive weight that would underflow keeps the
// smallest positive value: it still counts as a sample.
constexpr int kSafeExponent = 100;

// Equal weights, whatever their value, are the unweighted mean bit for bit:
// the set is averaged without them (no scaled sum can round differently).
const RotationSet& in_safe_range(const RotationSet& set, double largest, RotationSet& storage) {
  if (set.weighted() &&
      std::all_of(set.weights.begin(), set.weights.end(), [&](double w) { return w == largest; })) {
    storage.rotations = set.rotations;
    storage.labels.clear();
    storage.weights.clear();
    return storage;
  }
  int exponent = 0;
  std::frexp(largest, &exponent);
  if (!set.weighted() || std::abs(exponent) <= kSafeExponent) return set;
  storage.rotations = set.rotations;
  storage.labels.clear();
  storage.weights.resize(set.weights.size());
  for (std::size_t i = 0; i < set.weights.size(); ++i) {
    const double w = std::ldexp(set.weights[i], -exponent);
    storage.weights[i] =
        w == 0 && set.weights[i] > 0 ? std::numeric_limits<double>::denorm_min() : w;
  }
  return storage;
}

// The note and the caveats in one message, as the CLI prints it.
std::string join_message(const std::string& note, const std::vector<std::string>& warnings) {
  std::string out = note;
  for (const std::string& w : warnings) out += (out.empty() ? "" : "; ") + w;
  return out;
}

// One method on a validated set. A method the iterative ones start from still
// computes (and times) its own result, then offers it to `work`.
MethodResult run(const detail::MethodEntry& method, const RotationSet& set,
                 const SolverOptions& options, detail::SharedWork& work) {
  const auto start = std::chrono::steady_clock::now();
  detail::RawResult raw = method.run(set, options, work);
  const auto stop = std::chrono::steady_clock::now();
  work.offer(method.info.id, raw);
  MethodResult out;
  out.id = method.info.id;
  out.status = raw.status;
  out.rotation = canonical(raw.rotation);
  out.iterations = raw.iterations;
  out.time_ms = std::chrono::duration<double, std::milli>(stop - start).count();
  const bool axis_only = method.info.axis_only;
  // Never a number dressed as a result: a rotation (or an axis) that is not
  // finite and unit is a failure of the method, whatever it said.
  const bool unit =
      axis_only ? raw.axis && raw.axis->allFinite() && std::abs(raw.axis->norm() - 1.0) < 1e-12
                : out.rotation.coeffs().allFinite() && std::abs(out.rotation.norm() - 1.0) < 1e-12;
  if (out.status != Status::failed && !unit) {
    out.status = Status::failed;
    raw.message = std::string("the method produced a non-finite or non-unit ") +
                  (axis_only ? "axis" : "rotation") + " (an internal error)";
    raw.warnings.clear();
  }
  if (out.status == Status::failed) {
    out.rotation = Quat::Identity();
  } else {
    out.warnings = std::move(raw.warnings);
    // The spread check is about a mean rotation; an axis fit has its own.
    const std::vector<std::string>& spread =
        axis_only ? std::vector<std::string>{} : work.spread_warnings();
    out.warnings.insert(out.warnings.end(), spread.begin(), spread.end());
    if (axis_only) out.axis_only = raw.axis;
  }
  out.message = join_message(raw.message, out.warnings);
  if (out.status != Status::failed && options.residuals) {
    out.residual =
        summarize_residuals(set, out.axis_only ? axis_residual_angles(set, *out.axis_only)
                                               : residual_angles(set, out.rotation));
  }
  return out;
}

const detail::MethodEntry& entry(std::string_view id) {
  const detail::MethodEntry* m = detail::find_entry(id);
  if (!m) throw std::invalid_argument("unknown method '" + std::string(id) + "'");
  return *m;
}

}  // namespace

MethodResult average(std::string_view id, const RotationSet& set, const SolverOptions& options) {
  const detail::MethodEntry& method = entry(id);
  RotationSet storage;
  const RotationSet& safe = in_safe_range(set, validate(set), storage);
  detail::SharedWork work(safe);
  return run(method, safe, options, work);
}

// The moments, the spread check and the starts of the iterative methods (rva,
// eu-svd, qaa) are computed once for all of them.
std::vector<MethodResult> average_all(const std::vector<std::string>& ids, const RotationSet& set,
                                      const SolverOptions& options,
                                      const std::function<void(const MethodResult&)>& on_result) {
  std::vector<const detail::MethodEntry*> methods;
  for (const std::string& id : ids) methods.push_back(&entry(id));  // as average() would
  std::vector<MethodResult> out;
  if (methods.empty()) return out;
  out.reserve(methods.size());
  RotationSet storage;
  const RotationSet& safe = in_safe_range(set, validate(set), storage);
  detail::SharedWork work(safe);
  for (const detail::MethodEntry* m : methods) {
    out.push_back(run(*m, safe, options, work));
    if (on_result) on_result(out.back());
  }
  return out;
}

const MethodResult* find_result(const std::vector<MethodResult>& results, std::string_view id) {
  for (const MethodResult& r : results)
    if (r.id == id) return &r;
  return nullptr;
}

std::vector<double> residual_angles(const RotationSet& set, const Quat& mean) {
  std::vector<double> angles(set.size());
  const long long n = static_cast<long long>(set.size());
  const Quat* q = set.rotations.data();
  if (n < (long long)detail::kParallelThreshold) {  // no OpenMP region (its start-up) for a few
    for (long long i = 0; i < n; ++i) angles[i] = geodesic_distance(mean, q[i]);
    return angles;
  }
#pragma omp parallel for schedule(static)
  for (long long i = 0; i < n; ++i) angles[i] = geodesic_distance(mean, q[i]);
  return angles;
}

Residuals summarize_residuals(const RotationSet& set, std::vector<double> angles) {
  Residuals r;
  // Weights scaled by a power of two (exact) so their sum cannot overflow.
  int exponent = 0;
  if (set.weighted())
    std::frexp(*std::max_element(set.weights.begin(), set.weights.end()), &exponent);
  // Compensated sums (Neumaier): 10^5 equal terms summed plainly are off by 1e-11.
  double sum_w = 0, sum_sq = 0, c_w = 0, c_sq = 0;
  const auto add = [](double& sum, double& c, double x) {
    const double t = sum + x;
    c += std::abs(sum) >= std::abs(x) ? (sum - t) + x : (x - t) + sum;
    sum = t;
  };
  if (!set.weighted()) {  // every weight 1: the median of the angles themselves
    if (angles.empty()) return r;
    for (const double a : angles) {
      add(sum_w, c_w, 1.0);
      add(sum_sq, c_sq, a * a);
      r.max = std::max(r.max, a);
    }
    r.rms = std::sqrt((sum_sq + c_sq) / (sum_w + c_w));
    const std::size_t mid = angles.size() / 2;
    std::nth_element(angles.begin(), angles.begin() + mid, angles.end());
    r.median = angles[mid];
    if (angles.size() % 2 == 0)
      r.median = 0.5 * (r.median + *std::max_element(angles.begin(), angles.begin() + mid));
    return r;
  }
  std::vector<std::pair<double, double>> pairs;  // (angle, weight) with weight > 0
  pairs.reserve(angles.size());
  for (std::size_t i = 0; i < angles.size(); ++i) {
    if (!(set.weight(i) > 0)) continue;
    const double w =
        std::max(std::ldexp(set.weight(i), -exponent), std::numeric_limits<double>::denorm_min());
    add(sum_w, c_w, w);
    add(sum_sq, c_sq, w * angles[i] * angles[i]);
    r.max = std::max(r.max, angles[i]);
    pairs.emplace_back(angles[i], w);
  }
  if (pairs.empty()) return r;
  sum_w += c_w;
  sum_sq += c_sq;
  r.rms = std::sqrt(sum_sq / sum_w);
  std::sort(pairs.begin(), pairs.end());
  double acc = 0;
  for (std::size_t i = 0; i < pairs.size(); ++i) {  // weighted median: half the weight below
    acc += pairs[i].second;
    if (acc >= 0.5 * sum_w) {
      r.median = pairs[i].first;
      // Exactly half below: midpoint, as for an even count of unit weights.
      if (acc == 0.5 * sum_w && i + 1 < pairs.size())
        r.median = 0.5 * (r.median + pairs[i + 1].first);
      break;
    }
  }
  return r;
}

}  // namespace rotavg
