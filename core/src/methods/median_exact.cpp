#include "methods/median_exact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

namespace rotavg::detail {

std::optional<Quat> median_at_nearest_sample(const RotationSet& set, const Quat& estimate) {
  std::size_t nearest = set.size();
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (set.weight(i) == 0) continue;
    const double d = relative(estimate, set.rotations[i]).angle;
    if (d < best) best = d, nearest = i;
  }
  if (nearest == set.size()) return std::nullopt;
  const Quat& q = set.rotations[nearest];
  Vec3 pull = Vec3::Zero();
  double own = 0, noise = 0;
  for (std::size_t i = 0; i < set.size(); ++i) {
    const double w = set.weight(i);
    if (w == 0) continue;
    const Relative r = relative(q, set.rotations[i]);
    if (r.angle < 1e-15) {  // the sample itself, or a copy of it
      own += w;
      continue;
    }
    if (r.w < 1e-12) return std::nullopt;  // a sample at pi: not differentiable there
    pull += (w / r.norm) * r.vec;
    noise += w / r.angle;  // rounding of each unit vector, as in unit_sum_noise
  }
  const double slack = 16.0 * std::numeric_limits<double>::epsilon() * noise;
  if (pull.norm() <= own + slack) return canonical(q);
  return std::nullopt;
}

std::optional<MedianArc> median_arc(const RotationSet& set) {
  // Tangent coordinates at the first sample of non-zero weight.
  std::size_t first = 0;
  while (first < set.size() && set.weight(first) == 0) ++first;
  if (first == set.size()) return std::nullopt;
  const Quat& base = set.rotations[first];
  std::vector<Vec3> v;
  std::vector<std::size_t> index;
  Vec3 dir = Vec3::Zero();
  for (std::size_t i = 0; i < set.size(); ++i) {
    if (set.weight(i) == 0) continue;
    v.push_back(relative_log(relative(base, set.rotations[i])));
    index.push_back(i);
    if (v.back().norm() > dir.norm()) dir = v.back();
  }
  if (dir.norm() == 0) return std::nullopt;  // all at one rotation
  dir.normalize();
  // On one geodesic through `base`: every tangent vector along `dir`.
  std::vector<std::pair<double, std::size_t>> line;  // (coordinate, sample)
  for (std::size_t j = 0; j < v.size(); ++j) {
    if (v[j].cross(dir).norm() > 1e-12 * std::max(1.0, v[j].norm())) return std::nullopt;
    line.emplace_back(v[j].dot(dir), index[j]);
  }
  std::sort(line.begin(), line.end());
  if (line.back().first - line.front().first >= M_PI) return std::nullopt;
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
        << "in half, so every rotation on the " << ab.angle * 180 / M_PI
        << " deg arc between samples " << std::min(line[j].second, line[j + 1].second) + 1
        << " and " << std::max(line[j].second, line[j + 1].second) + 1
        << " is a median; this is the arc's midpoint";
    arc.caveat = msg.str();
    return arc;
  }
  return std::nullopt;
}

}  // namespace rotavg::detail
