#include "methods/median_exact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "methods/parallel_sum.hpp"
#include "rotavg/core/angles.hpp"

namespace rotavg::detail {

namespace {

struct Nearest {
  double angle = std::numeric_limits<double>::infinity();
  std::size_t index = 0;
  Nearest& operator+=(const Nearest& o) {  // the lower index on a tie: any thread count agrees
    if (o.angle < angle || (o.angle == angle && o.index < index)) *this = o;
    return *this;
  }
};

struct Pull {
  Vec3 sum = Vec3::Zero();  // sum w_i u_i over the other samples
  double own = 0;           // weight at the sample itself
  double noise = 0;         // sum w_i / t_i, for the rounding of each u_i
  long long at_pi = 0;
  Pull& operator+=(const Pull& o) {
    sum += o.sum, own += o.own, noise += o.noise, at_pi += o.at_pi;
    return *this;
  }
};

}  // namespace

std::optional<Quat> median_at_nearest_sample(const RotationSet& set, const Quat& estimate,
                                             double mean_distance) {
  const Nearest nearest = parallel_sum(set.size(), Nearest{}, [&](std::size_t i, Nearest& acc) {
    if (set.weight(i) == 0) return;
    const double d = relative(estimate, set.rotations[i]).angle;
    if (d < acc.angle) acc.angle = d, acc.index = i;
  });
  if (!(nearest.angle <= kNearSample * mean_distance)) return std::nullopt;
  const Quat& q = set.rotations[nearest.index];
  const Pull pull = parallel_sum(set.size(), Pull{}, [&](std::size_t i, Pull& acc) {
    const double w = set.weight(i);
    if (w == 0) return;
    const Relative r = relative(q, set.rotations[i]);
    if (r.angle < 1e-15) {  // the sample itself, or a copy of it
      acc.own += w;
      return;
    }
    if (r.w < 1e-12) ++acc.at_pi;  // not differentiable there
    acc.sum += (w / r.norm) * r.vec;
    acc.noise += w / r.angle;
  });
  if (pull.at_pi > 0) return std::nullopt;
  if (pull.sum.norm() <= pull.own + unit_sum_noise(pull.noise)) return canonical(q);
  return std::nullopt;
}

namespace {
// Whether v lies along the unit vector d, to rounding.
bool along(const Vec3& v, const Vec3& d) {
  return v.cross(d).norm() <= 1e-12 * std::max(1.0, v.norm());
}
}  // namespace

std::optional<MedianArc> median_arc(const RotationSet& set) {
  // Tangent coordinates at the first sample of non-zero weight. Pass 1: every
  // sample along the longest tangent vector so far (most sets fail at their
  // third sample); pass 2: coordinates along the longest of all.
  std::size_t first = 0;
  while (first < set.size() && set.weight(first) == 0) ++first;
  if (first == set.size()) return std::nullopt;
  const Quat& base = set.rotations[first];
  const auto tangent = [&](std::size_t i) {
    return relative_log(relative(base, set.rotations[i]));
  };
  Vec3 longest = Vec3::Zero();
  for (std::size_t i = first; i < set.size(); ++i) {
    if (set.weight(i) == 0) continue;
    const Vec3 v = tangent(i);
    if (v.norm() > longest.norm()) {
      if (!longest.isZero() && !along(longest, v.normalized())) return std::nullopt;
      longest = v;
    } else if (!longest.isZero() && !along(v, longest.normalized())) {
      return std::nullopt;
    }
  }
  if (longest.isZero()) return std::nullopt;  // all at one rotation
  const Vec3 dir = longest.normalized();
  std::vector<std::pair<double, std::size_t>> line;  // (coordinate, sample)
  for (std::size_t i = first; i < set.size(); ++i) {
    if (set.weight(i) == 0) continue;
    const Vec3 v = tangent(i);
    if (!along(v, dir)) return std::nullopt;
    line.emplace_back(v.dot(dir), i);
  }
  std::sort(line.begin(), line.end());
  if (line.back().first - line.front().first >= kPi) return std::nullopt;
  double total = 0;
  for (const auto& p : line) total += set.weight(p.second);
  double below = 0;
  for (std::size_t j = 0; j + 1 < line.size(); ++j) {
    below += set.weight(line[j].second);
    if (below != 0.5 * total) continue;
    const Quat& a = set.rotations[line[j].second];
    const Quat& b = set.rotations[line[j + 1].second];
    const Relative ab = relative(a, b);
    if (ab.angle == 0) return std::nullopt;  // the same rotation: the median is unique
    MedianArc arc;
    arc.length = ab.angle;
    arc.midpoint = canonical(a * quat_from_rotvec(0.5 * relative_log(ab)));
    std::ostringstream msg;
    msg << "the median is not unique: the samples lie on one geodesic and their weight splits "
        << "in half, so every rotation on the " << ab.angle * 180 / kPi
        << " deg arc between samples " << std::min(line[j].second, line[j + 1].second) + 1
        << " and " << std::max(line[j].second, line[j + 1].second) + 1
        << " is a median; this is the arc's midpoint";
    arc.caveat = msg.str();
    return arc;
  }
  return std::nullopt;
}

}  // namespace rotavg::detail
