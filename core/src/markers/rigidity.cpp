// The rigidity check of a fitted cluster: median fit RMS over the cluster's
// RMS radius, each pair's distance spread against its bound, and the markers
// whose distances to the others vary most.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "rotavg/core/markers_rigidity.hpp"
#include "rotavg/core/text.hpp"

namespace rotavg {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}

// Per kept frame: the median residual of the seen markers over their median
// distance from their median point in the reference shape; the median over frames.
double median_residual_ratio(const MarkerTrajectories& data, const MarkerFit& fit) {
  const std::size_t n = fit.marker_index.size();
  std::vector<double> per_frame;
  per_frame.reserve(fit.frame.size());
  std::vector<double> residual, radius;
  for (std::size_t i = 0; i < fit.frame.size(); ++i) {
    const std::size_t f = fit.frame[i];
    Vec3 ybar = Vec3::Zero(), pbar = Vec3::Zero();
    std::size_t seen = 0;
    for (std::size_t k = 0; k < n; ++k) {
      if (!data.seen(f, fit.marker_index[k])) continue;
      ybar += data.at(f, fit.marker_index[k]);
      pbar += fit.reference[k];
      ++seen;
    }
    ybar /= static_cast<double>(seen);
    pbar /= static_cast<double>(seen);
    const Eigen::Matrix3d r = fit.set.rotations[i].toRotationMatrix();
    residual.clear();
    Vec3 centre;  // the seen reference points' coordinate-wise median: far points cannot move it
    for (int axis = 0; axis < 3; ++axis) {
      radius.clear();
      for (std::size_t k = 0; k < n; ++k)
        if (data.seen(f, fit.marker_index[k])) radius.push_back(fit.reference[k][axis]);
      centre[axis] = median(radius);
    }
    radius.clear();
    for (std::size_t k = 0; k < n; ++k) {
      if (!data.seen(f, fit.marker_index[k])) continue;
      const Vec3 p = fit.reference[k] - pbar;
      residual.push_back((data.at(f, fit.marker_index[k]) - ybar - r * p).norm());
      radius.push_back((fit.reference[k] - centre).norm());
    }
    const double rad = median(radius);
    if (rad > 0.0) per_frame.push_back(median(residual) / rad);
  }
  return median(per_frame);
}

// Over the frames that see both markers of each pair: the count, mean and
// standard deviation of their distance.
struct PairSpreads {
  std::size_t n;
  std::vector<double> count, sum, sum_sq;
  std::size_t at(std::size_t a, std::size_t b) const { return std::min(a, b) * n + std::max(a, b); }
  bool counted(std::size_t a, std::size_t b) const { return count[at(a, b)] >= 2.0; }
  double mean(std::size_t a, std::size_t b) const { return sum[at(a, b)] / count[at(a, b)]; }
  double spread(std::size_t a, std::size_t b) const {
    const double m = mean(a, b);
    return std::sqrt(std::max(0.0, sum_sq[at(a, b)] / count[at(a, b)] - m * m));
  }
};

PairSpreads pair_spreads(const MarkerTrajectories& data, const std::vector<std::size_t>& index) {
  const std::size_t n = index.size();
  PairSpreads p{n, std::vector<double>(n * n, 0.0), std::vector<double>(n * n, 0.0),
                std::vector<double>(n * n, 0.0)};
  for (std::size_t f = 0; f < data.frames; ++f) {
    for (std::size_t a = 0; a < n; ++a) {
      if (!data.seen(f, index[a])) continue;
      for (std::size_t b = a + 1; b < n; ++b) {
        if (!data.seen(f, index[b])) continue;
        const double d = (data.at(f, index[a]) - data.at(f, index[b])).norm();
        p.count[a * n + b] += 1.0;
        p.sum[a * n + b] += d;
        p.sum_sq[a * n + b] += d * d;
      }
    }
  }
  return p;
}

}  // namespace

std::string Rigidity::few_frames_caveat() const {
  return "rigidity seen over only " + std::to_string(frames) + " frames (fewer than " +
         std::to_string(kRigidityMinFrames) +
         "): a body that hardly moves looks rigid over so short a capture";
}

std::string Rigidity::describe() const {
  std::string s = "the fit's median RMS " + significant(median_rms_mm, 3) + " mm is " +
                  significant(100.0 * rms_ratio, 3) + "% of the cluster's RMS radius " +
                  significant(rms_radius_mm, 3) + " mm";
  if (median_ratio > rms_ratio)
    s += ", a marker's median residual " + significant(100.0 * median_ratio, 3) +
         "% of its median distance from the centre";
  s += " (a rigid cluster: at most " + significant(100.0 * kRigidityBound, 3) + "%)";
  if (pair_excess > 1.0)
    s += "; " + pair + " are " + significant(pair_distance_mm, 3) +
         " mm apart and that varies by " + significant(pair_spread_mm, 3) +
         " mm (a rigid pair: at most " + significant(kPairSpreadMm, 3) + " mm or " +
         significant(100.0 * kPairSpreadFraction, 3) +
         "% of its distance): markers across a joint?";
  if (!worst.empty()) {
    s += "; the markers moving most against the others:";
    for (std::size_t i = 0; i < worst.size(); ++i)
      s += (i ? ", " : " ") + worst[i].first + " (" + significant(worst[i].second, 3) + " mm)";
  }
  return s;
}

Rigidity check_rigidity(const MarkerTrajectories& data, const MarkerFit& fit) {
  Rigidity r;
  double ss = 0.0;
  for (const Vec3& p : fit.reference) ss += p.squaredNorm();  // the reference is centred
  r.rms_radius_mm =
      fit.reference.empty() ? 0.0 : std::sqrt(ss / static_cast<double>(fit.reference.size()));
  r.median_rms_mm = median(fit.rms_mm);
  r.rms_ratio = r.rms_radius_mm > 0.0 ? r.median_rms_mm / r.rms_radius_mm : 0.0;
  r.median_ratio = median_residual_ratio(data, fit);
  r.ratio = std::max(r.rms_ratio, r.median_ratio);
  r.frames = fit.frame.size();
  const PairSpreads pairs = pair_spreads(data, fit.marker_index);
  const std::size_t n = fit.marker_index.size();
  std::vector<std::pair<std::string, double>> spread;  // each marker's largest pair spread
  for (std::size_t a = 0; a < n; ++a) {
    double worst = 0.0;
    for (std::size_t b = 0; b < n; ++b) {
      if (a == b || !pairs.counted(a, b)) continue;
      const double sd = pairs.spread(a, b), mean = pairs.mean(a, b);
      worst = std::max(worst, sd);
      const double excess = sd / std::max(kPairSpreadMm, kPairSpreadFraction * mean);
      if (a < b && excess > r.pair_excess) {
        r.pair_excess = excess;
        r.pair_spread_mm = sd;
        r.pair_distance_mm = mean;
        r.pair = fit.markers[a] + "-" + fit.markers[b];
      }
    }
    spread.emplace_back(fit.markers[a], worst);
  }
  if (r.rigid()) return r;
  std::stable_sort(spread.begin(), spread.end(),
                   [](const auto& x, const auto& y) { return x.second > y.second; });
  spread.resize(std::min<std::size_t>(spread.size(), 5));
  r.worst = std::move(spread);
  return r;
}

}  // namespace rotavg
