#include "rotavg/core/outliers.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "confidence/confidence_impl.hpp"
#include "methods/robust_scale.hpp"

namespace rotavg {
namespace {

constexpr int kMaxRounds = 50;  // inlier-set updates
// The reweighting cut on the squared distance: chi^2_3's 0.975 quantile.
constexpr double kReweightCut = 9.348403604496148;
// A covariance of the m samples within that cut, corrected for the truncation, varies as a
// sample covariance of fewer: the flags' F law takes kReweightEfficiency * m (in the manner
// of Hardin & Rocke 2005's Wishart degrees of freedom for the MCD; measured by
// tests/validation/outlier_rates: clean sets of 30 flagged at 1.8% with m, 1.0% with it).
constexpr double kReweightEfficiency = 0.85;

// Weights relative to the largest: their sums cannot overflow.
std::vector<double> relative_weights(const RotationSet& set) {
  std::vector<double> weight(set.size(), 1.0);
  if (!set.weighted()) return weight;
  if (set.weights.size() != set.size())
    throw std::invalid_argument("the weights do not match the rotations");
  for (double w : set.weights)
    if (!(std::isfinite(w) && w >= 0)) throw std::invalid_argument("bad weight");
  const double largest = *std::max_element(set.weights.begin(), set.weights.end());
  if (!(largest > 0)) throw std::invalid_argument("all weights are zero");
  for (std::size_t i = 0; i < set.size(); ++i) weight[i] = set.weights[i] / largest;
  return weight;
}

// The Gaussian's covariance from the samples `in`, which a cut at squared Mahalanobis
// distance c2 truncated: E[x x^T | x^T S^-1 x < c^2] = S P(chi^2_5 < c^2) / P(chi^2_3 < c^2)
// (Tallis 1963), with Bessel's correction for the effective count. False when fewer than
// four (effective) samples are in.
bool fit_inliers(const std::vector<Vec3>& e, const std::vector<double>& w,
                 const std::vector<char>& in, double c2, OutlierFlags& out) {
  double sum_w = 0, sum_w2 = 0;
  Vec3 sum = Vec3::Zero();
  for (std::size_t i = 0; i < e.size(); ++i) {
    if (!in[i]) continue;
    sum_w += w[i];
    sum_w2 += w[i] * w[i];
    sum += w[i] * e[i];
  }
  const double m = sum_w > 0 ? sum_w * sum_w / sum_w2 : 0;
  if (!(m >= 4)) return false;
  const Vec3 mean = sum / sum_w;
  Mat3 scatter = Mat3::Zero();
  for (std::size_t i = 0; i < e.size(); ++i)
    if (in[i]) scatter += w[i] * (e[i] - mean) * (e[i] - mean).transpose();
  const double truncation = detail::chi_square5_cdf(c2) / detail::chi_square3_cdf(c2);
  out.offset = mean;
  out.covariance = scatter / sum_w * (m / (m - 1)) / truncation;
  out.inliers = m;
  return true;
}

// The inverse of the covariance with its small directions raised to kDegenerateRatio of the
// largest standard deviation (and every one to kScaleFloor); fills std_dev and axes.
Mat3 floored_inverse(OutlierFlags& out) {
  Eigen::SelfAdjointEigenSolver<Mat3> eig(out.covariance);
  Vec3 var = eig.eigenvalues().reverse();
  Mat3 axes = eig.eigenvectors().rowwise().reverse();
  const double largest = std::max(var(0), detail::kScaleFloor * detail::kScaleFloor);
  const double floor = std::max(largest * kDegenerateRatio * kDegenerateRatio,
                                detail::kScaleFloor * detail::kScaleFloor);
  out.degenerate = false;
  for (int k = 0; k < 3; ++k) {
    if (var(k) < floor) {
      out.degenerate = out.degenerate || largest > detail::kScaleFloor * detail::kScaleFloor;
      var(k) = floor;
    }
  }
  out.std_dev = var.cwiseSqrt();
  out.axes = axes;
  out.covariance = axes * var.asDiagonal() * axes.transpose();
  return axes * var.cwiseInverse().asDiagonal() * axes.transpose();
}

// The squared-distance cut of a new Gaussian observation against the mean and covariance of
// m samples at upper tail `tail`: (m + 1)/m T^2(3, m) (the prediction form of Hotelling's
// T^2; Wilks 1962, "Mathematical Statistics", 8.4), chi^2_3 as m grows.
double squared_cut(double tail, double m) {
  if (m > kChiSquareInliers) return detail::chi_square3_upper_quantile(tail);
  return (m + 1) / m * detail::hotelling_upper_quantile(tail, 3, m);
}

// Fits `in` (cut at c2) and puts each sample's squared distance under that fit in d2.
bool refit(const std::vector<Vec3>& e, const std::vector<double>& w, const std::vector<char>& in,
           double c2, OutlierFlags& out, std::vector<double>& d2) {
  if (!fit_inliers(e, w, in, c2, out)) return false;
  const Mat3 inverse = floored_inverse(out);
  for (std::size_t i = 0; i < e.size(); ++i)
    d2[i] = (e[i] - out.offset).dot(inverse * (e[i] - out.offset));
  return true;
}

enum class Rule { grow, reweight };

// Refits `in` and takes the samples within the rule's cut until the set repeats; c2 is the
// cut `in` was taken at (its truncation), updated. Growing: the flags' own cut. Reweighting:
// also within chi^2_3(0.975). False when no fit was made.
bool settle(const std::vector<Vec3>& e, const std::vector<double>& w, Rule rule,
            std::vector<char>& in, double& c2, OutlierFlags& out, std::vector<double>& d2) {
  bool fitted = false;
  std::vector<char> previous;
  for (int round = 0; round < kMaxRounds && in != previous; ++round) {
    if (!refit(e, w, in, c2, out, d2)) break;
    fitted = true;
    previous = in;
    c2 = squared_cut(out.sample_level, out.inliers);
    if (rule == Rule::reweight) c2 = std::min(kReweightCut, c2);
    for (std::size_t i = 0; i < e.size(); ++i) in[i] = w[i] > 0 && d2[i] <= c2;
  }
  return fitted;
}

double weight_in(const std::vector<double>& w, const std::vector<char>& in) {
  double sum = 0;
  for (std::size_t i = 0; i < w.size(); ++i) sum += in[i] ? w[i] : 0;
  return sum;
}

// The MCD's concentration steps (Rousseeuw & Van Driessen 1999): the MCD's coverage,
// (n + 4)/2 of n samples' weight, nearest under the current fit, refitted until that
// set repeats; c2 becomes its truncation (chi^2_3 at its share).
void concentrate(const std::vector<Vec3>& e, const std::vector<double>& w, std::vector<char>& in,
                 double& c2, OutlierFlags& out, std::vector<double>& d2) {
  const double total = weight_in(w, std::vector<char>(w.size(), 1));
  const double need = total * std::min(1.0, (double(e.size()) + 4) / (2.0 * double(e.size())));
  std::vector<std::size_t> order(e.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::vector<char> previous;
  for (int round = 0; round < kMaxRounds && in != previous; ++round) {
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return d2[a] < d2[b]; });
    previous = in;
    in.assign(e.size(), 0);
    double sum = 0;
    for (std::size_t k = 0; k < order.size() && sum < need; ++k) {
      if (!(w[order[k]] > 0)) continue;
      in[order[k]] = 1;
      sum += w[order[k]];
    }
    c2 = detail::chi_square3_upper_quantile(std::max(1 - sum / total, 1e-6));
    if (!refit(e, w, in, c2, out, d2)) return;
  }
}

}  // namespace

OutlierFlags flag_outliers(const RotationSet& set, const Quat& center, double level,
                           std::string method) {
  if (!(level > 0 && level < 1))
    throw std::invalid_argument("the outlier level must be between 0 and 1 (exclusive)");
  if (set.rotations.empty()) throw std::invalid_argument("no rotations to flag");
  const std::vector<double> weight = relative_weights(set);
  const std::size_t n = set.size();
  OutlierFlags out;
  out.method = std::move(method);
  out.center = center;
  out.level = level;
  // Sidak: 1 - (1 - alpha_n)^n = alpha.
  out.sample_level = -std::expm1(std::log1p(-level) / double(n));
  const Quat to_center = center.conjugate();
  std::vector<Vec3> e(n);
  std::vector<double> residual(n);
  for (std::size_t i = 0; i < n; ++i) {
    e[i] = rotvec_from_quat(to_center * set.rotations[i]);  // log(C^-1 R_i), Eq. 17
    residual[i] = e[i].norm();
  }
  // The start: the isotropic scale's inliers (robust_scale.hpp).
  out.scale = detail::robust_scale(residual, weight);
  std::vector<char> in(n, 0);
  for (std::size_t i = 0; i < n; ++i)
    in[i] = weight[i] > 0 && residual[i] <= detail::kInlierCut * out.scale;
  // Then until the inlier set repeats, growing: the samples not flagged (the cut of the test
  // itself, so a sparse swing's gaps do not stop the set growing). When that leaves under
  // half of the weight (a swing of few samples, stuck on one end), the MCD's concentration
  // steps from there and growing again. Last, reweighting: the samples within chi^2_3(0.975)
  // (the reweighted MCD's cut, Rousseeuw & Van Driessen 1999), well inside the flags' cut,
  // so a sample near the flags' cut is left out of the covariance it is tested against (it
  // does not mask itself): a sample tested is a new observation, the law of squared_cut.
  std::vector<double> d2(n, 0.0);
  double c2 = detail::kInlierCut * detail::kInlierCut;
  bool fitted = settle(e, weight, Rule::grow, in, c2, out, d2);
  if (fitted && 2 * weight_in(weight, in) < weight_in(weight, std::vector<char>(n, 1))) {
    concentrate(e, weight, in, c2, out, d2);
    settle(e, weight, Rule::grow, in, c2, out, d2);
  }
  if (fitted) settle(e, weight, Rule::reweight, in, c2, out, d2);
  if (!fitted) {  // fewer than four inliers: the isotropic scale alone
    out.offset = Vec3::Zero();
    out.covariance = out.scale * out.scale * Mat3::Identity();
    floored_inverse(out);
    out.inliers = 4;
    for (std::size_t i = 0; i < n; ++i) d2[i] = residual[i] * residual[i] / (out.scale * out.scale);
  }
  out.threshold =
      std::sqrt(squared_cut(out.sample_level, std::max(4.0, kReweightEfficiency * out.inliers)));
  out.score.resize(n);
  out.flagged.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    out.score[i] = std::sqrt(d2[i]);
    out.flagged[i] = out.score[i] > out.threshold;
    out.count += out.flagged[i];
  }
  return out;
}

OutlierFlags flag_outliers(const RotationSet& set, double level, const SolverOptions& options,
                           const std::vector<MethodResult>& results) {
  if (!(level > 0 && level < 1))
    throw std::invalid_argument("the outlier level must be between 0 and 1 (exclusive)");
  const MethodResult* given = find_result(results, "ri-trim");
  const MethodResult computed = given ? MethodResult{} : average("ri-trim", set, options);
  const MethodResult& robust = given ? *given : computed;
  if (robust.status == Status::failed)
    throw std::runtime_error("ri-trim failed: " + robust.message);
  return flag_outliers(set, robust.rotation, level, "ri-trim");
}

OutlierFlags flags_of_whole_set(const OutlierFlags& subset, const std::vector<std::size_t>& index,
                                std::size_t n) {
  OutlierFlags out = subset;
  out.score.assign(n, std::nan(""));
  out.flagged.assign(n, 0);
  for (std::size_t k = 0; k < index.size() && k < subset.score.size(); ++k) {
    out.score.at(index[k]) = subset.score[k];
    out.flagged.at(index[k]) = subset.flagged[k];
  }
  return out;
}

}  // namespace rotavg
