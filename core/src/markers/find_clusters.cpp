// Rigid clusters found in a capture: the pairs of markers whose distance
// stays within a tolerance over the frames that see both, then the maximal
// sets whose every pair is rigid (Bron & Kerbosch 1973, with pivoting).
#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>

#include "rotavg/core/markers_survey.hpp"
#include "rotavg/core/text.hpp"

namespace rotavg {
namespace {

constexpr std::size_t kCliqueBudget = 200000;  // recursion steps; a whole-body tangle stops there

struct PairStats {
  std::vector<double> count, sum, sum_sq;  // n x n, upper triangle used
};

// Per pair of candidates, over the frames that see both: count, sum and sum
// of squares of their distance.
PairStats pair_stats(const MarkerTrajectories& data, const std::vector<std::size_t>& cand) {
  const std::size_t n = cand.size();
  PairStats s{std::vector<double>(n * n, 0.0), std::vector<double>(n * n, 0.0),
              std::vector<double>(n * n, 0.0)};
  std::vector<Vec3> pos(n);
  std::vector<std::uint8_t> seen(n);
  for (std::size_t f = 0; f < data.frames; ++f) {
    for (std::size_t a = 0; a < n; ++a) {
      pos[a] = data.at(f, cand[a]);
      seen[a] = data.seen(f, cand[a]) ? 1 : 0;
    }
    for (std::size_t a = 0; a < n; ++a) {
      if (!seen[a]) continue;
      for (std::size_t b = a + 1; b < n; ++b) {
        if (!seen[b]) continue;
        const double d = (pos[a] - pos[b]).norm();
        s.count[a * n + b] += 1.0;
        s.sum[a * n + b] += d;
        s.sum_sq[a * n + b] += d * d;
      }
    }
  }
  return s;
}

double pair_sd(const PairStats& s, std::size_t n, std::size_t a, std::size_t b) {
  if (a > b) std::swap(a, b);
  const double c = s.count[a * n + b];
  if (c < 2.0) return INFINITY;
  const double mean = s.sum[a * n + b] / c;
  return std::sqrt(std::max(0.0, s.sum_sq[a * n + b] / c - mean * mean));
}

// Every maximal clique of the graph `adj` (n x n), at most kCliqueBudget steps.
std::vector<std::vector<std::size_t>> maximal_cliques(const std::vector<std::uint8_t>& adj,
                                                      std::size_t n, std::size_t min_size) {
  std::vector<std::vector<std::size_t>> out;
  std::size_t steps = 0;
  std::vector<std::size_t> r;
  std::function<void(std::vector<std::size_t>, std::vector<std::size_t>)> grow =
      [&](std::vector<std::size_t> p, std::vector<std::size_t> x) {
        if (++steps > kCliqueBudget) return;
        if (p.empty() && x.empty()) {
          if (r.size() >= min_size) out.push_back(r);
          return;
        }
        // The pivot: the vertex of P u X with the most neighbours in P.
        std::size_t pivot = p.empty() ? x[0] : p[0], best = 0;
        for (const auto* set : {&p, &x}) {
          for (std::size_t u : *set) {
            std::size_t k = 0;
            for (std::size_t v : p) k += adj[u * n + v];
            if (k >= best) best = k, pivot = u;
          }
        }
        const std::vector<std::size_t> todo = p;
        for (std::size_t v : todo) {
          if (adj[pivot * n + v]) continue;
          std::vector<std::size_t> p2, x2;
          for (std::size_t u : p)
            if (adj[v * n + u]) p2.push_back(u);
          for (std::size_t u : x)
            if (adj[v * n + u]) x2.push_back(u);
          r.push_back(v);
          grow(std::move(p2), std::move(x2));
          r.pop_back();
          p.erase(std::find(p.begin(), p.end(), v));
          x.push_back(v);
        }
      };
  std::vector<std::size_t> all(n);
  for (std::size_t i = 0; i < n; ++i) all[i] = i;
  grow(all, {});
  return out;
}

// Whether --markers can name marker k alone: no other marker of its label
// (in any case), no comma, no blank at either end.
bool nameable(const MarkerTrajectories& data, std::size_t k) {
  const std::string& l = data.labels[k];
  if (l.empty() || l.find(',') != std::string::npos || l.front() == ' ' || l.back() == ' ')
    return false;
  const std::string low = lower_ascii(l);
  for (std::size_t i = 0; i < data.markers(); ++i)
    if (i != k && lower_ascii(data.labels[i]) == low) return false;
  return true;
}

std::size_t frames_seeing_all(const MarkerTrajectories& data, const std::vector<std::size_t>& m) {
  std::size_t frames = 0;
  for (std::size_t f = 0; f < data.frames; ++f) {
    bool all = true;
    for (std::size_t k : m) all = all && data.seen(f, k);
    frames += all ? 1 : 0;
  }
  return frames;
}

// The mean over the frames that see every marker of the RMS distance from
// their centroid.
double rms_radius(const MarkerTrajectories& data, const std::vector<std::size_t>& m) {
  double sum = 0.0;
  std::size_t frames = 0;
  for (std::size_t f = 0; f < data.frames; ++f) {
    bool all = true;
    for (std::size_t k : m) all = all && data.seen(f, k);
    if (!all) continue;
    Vec3 c = Vec3::Zero();
    for (std::size_t k : m) c += data.at(f, k);
    c /= static_cast<double>(m.size());
    double ss = 0.0;
    for (std::size_t k : m) ss += (data.at(f, k) - c).squaredNorm();
    sum += std::sqrt(ss / static_cast<double>(m.size()));
    ++frames;
  }
  return frames ? sum / static_cast<double>(frames) : 0.0;
}

}  // namespace

std::string RigidCluster::list() const {
  std::string s;
  for (const std::string& l : labels) s += (s.empty() ? "" : ",") + l;
  return s;
}

std::vector<RigidCluster> find_rigid_clusters(const MarkerTrajectories& data,
                                              const ClusterSearch& search) {
  const std::vector<bool> model = model_outputs(data);
  const double min_common = std::max(3.0, search.min_common * static_cast<double>(data.frames));
  std::vector<std::size_t> cand;  // markers seen often enough, not model outputs
  for (std::size_t k = 0; k < data.markers(); ++k) {
    if (model[k] || !nameable(data, k)) continue;
    std::size_t seen = 0;
    for (std::size_t f = 0; f < data.frames; ++f) seen += data.seen(f, k) ? 1 : 0;
    if (static_cast<double>(seen) >= min_common) cand.push_back(k);
  }
  const std::size_t n = cand.size();
  const PairStats s = pair_stats(data, cand);
  std::vector<std::uint8_t> adj(n * n, 0);
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      const double c = s.count[a * n + b];
      if (c < min_common) continue;
      const double mean = s.sum[a * n + b] / c;
      const double sd = pair_sd(s, n, a, b);
      if (mean > 0.0 && sd <= std::max(search.spread_mm, search.spread_fraction * mean))
        adj[a * n + b] = adj[b * n + a] = 1;
    }
  }
  // Each maximal clique, scored: more markers first, then the smaller spread.
  struct Candidate {
    std::vector<std::size_t> members;  // indices into cand
    double spread;
  };
  const auto spread_of = [&](const std::vector<std::size_t>& m) {
    double worst = 0.0;
    for (std::size_t i = 0; i < m.size(); ++i)
      for (std::size_t j = i + 1; j < m.size(); ++j)
        worst = std::max(worst, pair_sd(s, n, m[i], m[j]));
    return worst;
  };
  std::vector<Candidate> cliques;
  for (std::vector<std::size_t>& m : maximal_cliques(adj, n, search.min_markers))
    cliques.push_back({std::move(m), 0.0});
  for (Candidate& c : cliques) c.spread = spread_of(c.members);
  std::vector<std::uint8_t> taken(n, 0);
  std::vector<RigidCluster> out;
  for (;;) {
    // The best clique left, of the markers not yet taken.
    std::sort(cliques.begin(), cliques.end(), [](const Candidate& a, const Candidate& b) {
      return a.members.size() != b.members.size() ? a.members.size() > b.members.size()
                                                  : a.spread < b.spread;
    });
    if (cliques.empty() || cliques[0].members.size() < search.min_markers) break;
    Candidate best = cliques[0];
    cliques.erase(cliques.begin());
    std::vector<std::size_t> file;
    for (std::size_t a : best.members) file.push_back(cand[a]);
    std::sort(file.begin(), file.end());
    // Some frame must see it whole (the fit's reference shape): drop the
    // markers with most gaps until one does.
    std::size_t frames = frames_seeing_all(data, file);
    while (frames == 0 && file.size() > search.min_markers) {
      std::size_t worst = 0, worst_seen = data.frames + 1;
      for (std::size_t i = 0; i < file.size(); ++i) {
        std::size_t seen = 0;
        for (std::size_t f = 0; f < data.frames; ++f) seen += data.seen(f, file[i]) ? 1 : 0;
        if (seen < worst_seen) worst_seen = seen, worst = i;
      }
      file.erase(file.begin() + static_cast<std::ptrdiff_t>(worst));
      frames = frames_seeing_all(data, file);
    }
    if (frames == 0) continue;
    RigidCluster c;
    c.markers = file;
    for (std::size_t k : file) c.labels.push_back(data.labels[k]);
    c.frames = frames;
    c.rms_radius_mm = rms_radius(data, file);
    std::vector<std::size_t> members;
    for (std::size_t k : file)
      members.push_back(
          static_cast<std::size_t>(std::find(cand.begin(), cand.end(), k) - cand.begin()));
    c.spread_mm = spread_of(members);
    out.push_back(std::move(c));
    for (std::size_t a : members) taken[a] = 1;
    // The other cliques lose the markers now taken.
    for (Candidate& other : cliques) {
      other.members.erase(std::remove_if(other.members.begin(), other.members.end(),
                                         [&](std::size_t a) { return taken[a] != 0; }),
                          other.members.end());
      other.spread = spread_of(other.members);
    }
  }
  return out;
}

}  // namespace rotavg
