// Asymptotic regions. Every method but rva is an M-estimator on SO(3): its
// estimate solves sum w_i psi(v_i) = 0, v_i = log(estimate^-1 q_i), so its
// error has the sandwich covariance H^-1 B H^-1 with H = sum w_i dpsi_i/de and
// B = sum w_i^2 psi_i psi_i^T (Huber 1967; Chang & Rivest 2001, Ann. Stat. 29,
// Thm. 1, for location in group models). For a radial score psi = g(t) u the
// skew part of dpsi/de cancels at the root, leaving the closed forms below.
// rva is a mean of rotation vectors: its covariance is that of the mean, carried
// to the tangent space at the estimate by the right Jacobian (delta method).
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <sstream>

#include "confidence/confidence_impl.hpp"
#include "methods/method_impl.hpp"
#include "methods/riemannian_common.hpp"
#include "methods/robust_scale.hpp"
#include "rotavg/core/angles.hpp"

namespace rotavg::detail {
namespace {

enum class Score { geodesic_mean, geodesic_median, chordal, quaternion, rotvec, none };

Score score_of(std::string_view id) {
  if (id == "ri-m" || id == "ri-rv") return Score::geodesic_mean;
  if (id == "ri-l1") return Score::geodesic_median;
  if (id == "eu-svd" || id == "eu-pd") return Score::chordal;
  if (id == "qaa") return Score::quaternion;
  if (id == "rva") return Score::rotvec;
  return Score::none;  // a method without a formula here gets no asymptotic region
}

struct Sandwich {
  Mat3 bread = Mat3::Zero();  // H
  Mat3 meat = Mat3::Zero();   // B
  std::size_t at_cut_locus = 0;
};

// One sample's score psi and its derivative H_i (symmetric part), for weight w.
void add_sample(Score score, const Relative& r, double w, Sandwich& s) {
  const double t = r.angle;
  const Vec3 u = r.norm > 0 ? Vec3(r.vec / r.norm) : Vec3::Zero();
  const Mat3 along = u * u.transpose(), across = Mat3::Identity() - along;
  Vec3 psi = Vec3::Zero();
  Mat3 h = Mat3::Zero();
  switch (score) {
    case Score::geodesic_mean:  // psi = v (Eq. 16-18): H_i = u u^T + (t/2) cot(t/2) (I - u u^T)
      if (r.w < kCutLocusW) ++s.at_cut_locus;
      psi = relative_log(r);
      h = half_squared_distance_hessian(r);
      break;
    case Score::geodesic_median:  // psi = u (Weiszfeld): H_i = (1/2) cot(t/2) (I - u u^T)
      if (r.w < kCutLocusW) ++s.at_cut_locus;
      if (t < 1e-10) return;  // the median on a sample: that sample has no score
      psi = u;
      h = (0.5 * r.w / r.norm) * across;
      break;
    case Score::chordal:  // psi = sin(t) u (max tr(R^T M), Eq. 2): H_i = cos t uu^T + cos^2(t/2) P
      psi = 2 * r.w * r.vec;
      h = (2 * r.w * r.w - 1) * along + r.w * r.w * across;
      break;
    case Score::quaternion:  // psi = sin(t/2) u (vector part of Eq. 7): H_i = cos(t/2) I / 2
      psi = r.vec;
      h = 0.5 * r.w * Mat3::Identity();
      break;
    case Score::rotvec:
    case Score::none:
      return;
  }
  s.bread += w * h;
  s.meat += (w * w) * psi * psi.transpose();
}

// The median's bread with each sample's distance to the median of the others, t_i + w_i
// u_i^T H^-1 u_i (the median moves H^-1 w_i u_i away from sample i when it is left out:
// Sigma u_j = 0 to first order), twice: the estimate is drawn to the samples near it, so
// their 1/t overstates the density at the median and the plain sandwich is too small at
// small n. Returns the inverse.
Mat3 median_bread_left_out(const RotationSet& set, const Quat& estimate, double scale,
                           Mat3 inverse) {
  for (int pass = 0; pass < 2; ++pass) {
    Mat3 bread = Mat3::Zero();
    for (std::size_t i = 0; i < set.size(); ++i) {
      const double w = set.weight(i) / scale;
      const Relative r = relative(estimate, set.rotations[i]);
      if (!(w > 0) || r.angle < 1e-10) continue;
      const Vec3 u = r.vec / r.norm;
      const double t = std::min(r.angle + w * u.dot(inverse * u), kPi);
      bread += w * (0.5 / std::tan(t / 2)) * (Mat3::Identity() - u * u.transpose());
    }
    const Eigen::SelfAdjointEigenSolver<Mat3> eig(bread);
    if (!(eig.eigenvalues()(0) > 0)) return inverse;
    inverse = eig.eigenvectors() * eig.eigenvalues().cwiseInverse().asDiagonal() *
              eig.eigenvectors().transpose();
  }
  return inverse;
}

// Cov of rva's estimate: Jr C_phi Jr^T, C_phi = sum w_i^2 (phi_i - mean)(..)^T / (sum w)^2.
Mat3 rotvec_mean_covariance(const RotationSet& set, double scale) {
  Vec3 mean = Vec3::Zero();
  double sum_w = 0;
  for (std::size_t i = 0; i < set.size(); ++i) {
    const double w = set.weight(i) / scale;
    mean += w * rotvec_from_quat(set.rotations[i]);  // Eq. 19
    sum_w += w;
  }
  mean /= sum_w;
  Mat3 c = Mat3::Zero();
  for (std::size_t i = 0; i < set.size(); ++i) {
    const double w = set.weight(i) / scale;
    const Vec3 d = rotvec_from_quat(set.rotations[i]) - mean;
    c += (w * w) * d * d.transpose();
  }
  const Mat3 jr = right_jacobian(mean);  // exp(mean + d) = exp(mean) exp(Jr d)
  return jr * (c / (sum_w * sum_w)) * jr.transpose();
}

ConfidenceOutcome none(std::string reason) { return {std::nullopt, std::move(reason)}; }

// ri-trim is the geodesic mean of its inliers: the region of that mean (the sandwich of
// ri-rv) over the samples within kInlierCut sigma of the estimate, sigma the robust scale
// about it (robust_scale.hpp, the fixed point ri-trim stopped at). The cut is treated as
// fixed: the inliers' sandwich is that of the truncated law.
RotationSet trimmed_inliers(const RotationSet& set, const Quat& estimate) {
  const std::vector<double> residual = residual_angles(set, estimate);
  std::vector<double> weight(set.size());
  double largest = 0;
  for (std::size_t i = 0; i < set.size(); ++i) largest = std::max(largest, set.weight(i));
  for (std::size_t i = 0; i < set.size(); ++i) weight[i] = set.weight(i) / largest;
  const double cut = std::min(kInlierCut * robust_scale(residual, weight), kPi);
  RotationSet inliers;
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (!(weight[i] > 0) || residual[i] > cut) continue;
    inliers.rotations.push_back(set.rotations[i]);
    if (set.weighted()) inliers.weights.push_back(set.weights[i]);
  }
  return inliers;
}

}  // namespace

ConfidenceOutcome asymptotic_region(std::string_view id, const RotationSet& set,
                                    const Quat& estimate, const ConfidenceOptions& options) {
  if (id == "ri-trim")
    return asymptotic_region("ri-rv", trimmed_inliers(set, estimate), estimate, options);
  const double n_eff = effective_sample_count(set);
  if (!(n_eff >= 4)) {
    std::ostringstream msg;
    msg << "the asymptotic region needs at least 4 effective samples, the set has " << n_eff;
    return none(msg.str());
  }
  double scale = 0;  // weights divided by the largest: the sums cannot overflow
  for (std::size_t i = 0; i < set.size(); ++i) scale = std::max(scale, set.weight(i));
  const Score score = score_of(id);
  if (score == Score::none) return none("no asymptotic formula for this method (use --bootstrap)");
  Mat3 cov;
  if (score == Score::rotvec) {
    cov = rotvec_mean_covariance(set, scale);
  } else {
    Sandwich s;
    for (std::size_t i = 0; i < set.size(); ++i) {
      const double w = set.weight(i) / scale;
      if (w > 0) add_sample(score, relative(estimate, set.rotations[i]), w, s);
    }
    if (s.at_cut_locus > 0)
      return none("a sample lies 180 degrees from the estimate, where the cost is not smooth");
    const Eigen::SelfAdjointEigenSolver<Mat3> eig(s.bread);
    if (!(eig.eigenvalues()(0) > 1e-9 * eig.eigenvalues()(2)))
      return none(
          "the method's cost is not locally convex at the estimate: the samples are too spread "
          "for the asymptotic formula (try --bootstrap)");
    Mat3 inverse = eig.eigenvectors() * eig.eigenvalues().cwiseInverse().asDiagonal() *
                   eig.eigenvectors().transpose();
    if (score == Score::geodesic_median)
      inverse = median_bread_left_out(set, estimate, scale, inverse);
    cov = inverse * s.meat * inverse;  // H^-1 B H^-1
  }
  cov *= n_eff / (n_eff - 1);  // the residuals are about the estimate, not the truth
  cov = 0.5 * (cov + cov.transpose());
  if (!(cov.trace() > 0) || !cov.allFinite())
    return none("the samples are one rotation: there is no spread to estimate an error from");
  Confidence region;
  region.level = options.level;
  region.kind = ConfidenceKind::asymptotic;
  region.effective_n = n_eff;
  region.covariance = cov;
  // Radius^2: Hotelling's T^2 quantile for n_eff, chi-square(3) as n_eff grows.
  fill_ellipsoid(cov, hotelling_quantile(options.level, 3, n_eff), region);
  fill_axis_and_angle(cov, estimate, region);
  return {region, ""};
}

}  // namespace rotavg::detail
