// Entry point: validates the input, runs and times one method, adds residuals.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "methods/method_impl.hpp"
#include "methods/parallel_sum.hpp"

namespace rotavg {
namespace {

void validate(const RotationSet& set) {
  if (set.rotations.empty()) throw std::invalid_argument("no rotations to average");
  if (!set.weighted()) return;
  if (set.weights.size() != set.rotations.size()) {
    std::ostringstream msg;
    msg << set.weights.size() << " weights for " << set.rotations.size() << " rotations";
    throw std::invalid_argument(msg.str());
  }
  double sum = 0;
  for (std::size_t i = 0; i < set.weights.size(); ++i) {
    const double w = set.weights[i];
    if (!std::isfinite(w) || w < 0) {
      std::ostringstream msg;
      msg << "weight of sample " << i + 1 << " is " << w << ": weights must be finite and >= 0";
      throw std::invalid_argument(msg.str());
    }
    sum += w;
  }
  if (!(sum > 0)) throw std::invalid_argument("all weights are zero");
}

detail::RawResult dispatch(std::string_view id, const RotationSet& set, const SolverOptions& o,
                           detail::StartEstimates& starts) {
  if (id == "eu-svd") return detail::eu_svd(set);
  if (id == "eu-pd") return detail::eu_pd(set);
  if (id == "ri-m") return detail::ri_m(set, o, starts);
  if (id == "ri-rv") return detail::ri_rv(set, o, starts);
  if (id == "qaa") return detail::qaa(set);
  if (id == "rva") return detail::rva(set);
  if (id == "ri-l1") return detail::ri_l1(set, o, starts);
  throw std::invalid_argument("unknown method '" + std::string(id) + "'");
}

// One method on a validated set. A method the iterative ones start from still
// computes (and times) its own result, then offers it to `starts`.
MethodResult run(std::string_view id, const RotationSet& set, const SolverOptions& options,
                 detail::StartEstimates& starts) {
  const auto start = std::chrono::steady_clock::now();
  detail::RawResult raw = dispatch(id, set, options, starts);
  const auto stop = std::chrono::steady_clock::now();
  starts.offer(id, raw);
  MethodResult out;
  out.id = std::string(id);
  out.status = raw.status;
  out.message = std::move(raw.message);
  out.rotation = canonical(raw.rotation);
  out.iterations = raw.iterations;
  out.time_ms = std::chrono::duration<double, std::milli>(stop - start).count();
  if (out.status != Status::failed && options.residuals) {
    out.residual = summarize_residuals(set, residual_angles(set, out.rotation));
  }
  return out;
}

void check_id(std::string_view id) {
  if (!find_method(id)) throw std::invalid_argument("unknown method '" + std::string(id) + "'");
}

}  // namespace

MethodResult average(std::string_view id, const RotationSet& set, const SolverOptions& options) {
  check_id(id);
  validate(set);
  detail::StartEstimates starts(set);
  return run(id, set, options, starts);
}

// The starts of the iterative methods (rva, eu-svd, qaa) are computed once for
// all of them.
std::vector<MethodResult> average_all(const std::vector<std::string>& ids, const RotationSet& set,
                                      const SolverOptions& options) {
  std::vector<MethodResult> out;
  out.reserve(ids.size());
  detail::StartEstimates starts(set);
  for (const std::string& id : ids) {
    check_id(id);
    if (out.empty()) validate(set);  // as average() would, in the same order
    out.push_back(run(id, set, options, starts));
  }
  return out;
}

std::vector<double> residual_angles(const RotationSet& set, const Quat& mean) {
  std::vector<double> angles(set.size());
  const long long n = static_cast<long long>(set.size());
  const Quat* q = set.rotations.data();
#pragma omp parallel for schedule(static) if (n >= (long long)detail::kParallelThreshold)
  for (long long i = 0; i < n; ++i) angles[i] = geodesic_distance(mean, q[i]);
  return angles;
}

Residuals summarize_residuals(const RotationSet& set, const std::vector<double>& angles) {
  Residuals r;
  double sum_w = 0, sum_sq = 0;
  std::vector<std::pair<double, double>> pairs;  // (angle, weight) with weight > 0
  pairs.reserve(angles.size());
  for (std::size_t i = 0; i < angles.size(); ++i) {
    const double w = set.weight(i);
    if (w <= 0) continue;
    sum_w += w;
    sum_sq += w * angles[i] * angles[i];
    r.max = std::max(r.max, angles[i]);
    pairs.emplace_back(angles[i], w);
  }
  if (pairs.empty()) return r;
  r.rms = std::sqrt(sum_sq / sum_w);
  if (!set.weighted()) {
    const std::size_t mid = pairs.size() / 2;
    std::nth_element(pairs.begin(), pairs.begin() + mid, pairs.end());
    r.median = pairs[mid].first;
    if (pairs.size() % 2 == 0) {
      const double lower = std::max_element(pairs.begin(), pairs.begin() + mid)->first;
      r.median = 0.5 * (r.median + lower);
    }
    return r;
  }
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
