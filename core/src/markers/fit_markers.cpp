// Every frame's rotation of the marker cluster: the reference shape (the
// first complete frame, or the mean shape in the mean pose by generalised
// Procrustes analysis, Gower 1975, Psychometrika 40:33), then one rigid fit
// per frame.
#include <omp.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "io/huge_pages.hpp"
#include "rotavg/core/markers.hpp"

namespace rotavg {
namespace {

constexpr std::size_t kBlock = 4096;  // frames per block of the shape sums: fixed, so the
                                      // sums' bits do not depend on the thread count

struct Cluster {
  const MarkerTrajectories& data;
  std::vector<std::size_t> index;  // the cluster's markers in the file

  std::size_t size() const { return index.size(); }
  // The frame's cluster positions and visibility, gathered.
  void gather(std::size_t frame, Vec3* pos, std::uint8_t* seen) const {
    for (std::size_t k = 0; k < index.size(); ++k) {
      pos[k] = data.at(frame, index[k]);
      seen[k] = data.seen(frame, index[k]) ? 1 : 0;
    }
  }
};

// Why no frame sees the whole cluster: the markers never seen, else the least seen.
std::string no_reference_message(const Cluster& cluster) {
  std::vector<std::pair<std::size_t, std::size_t>> seen;  // frames seeing it, position
  for (std::size_t k = 0; k < cluster.size(); ++k) {
    std::size_t n = 0;
    for (std::size_t f = 0; f < cluster.data.frames; ++f)
      n += cluster.data.seen(f, cluster.index[k]) ? 1 : 0;
    seen.emplace_back(n, k);
  }
  std::stable_sort(seen.begin(), seen.end());
  std::string names;
  const bool never = !seen.empty() && seen[0].first == 0;
  for (std::size_t i = 0; i < seen.size() && i < 5 && (!never || seen[i].first == 0); ++i)
    names += (names.empty() ? "" : ", ") + cluster.data.labels[cluster.index[seen[i].second]];
  return "no frame sees every marker of the cluster (" +
         std::string(never ? "never seen: " : "seen least: ") + names +
         "): no reference shape; choose the markers with --markers (rotavg markers FILE --list "
         "shows each marker's gaps)";
}

std::vector<Vec3> centred(std::vector<Vec3> shape) {
  Vec3 c = Vec3::Zero();
  for (const Vec3& p : shape) c += p;
  c /= static_cast<double>(shape.size());
  for (Vec3& p : shape) p -= c;
  return shape;
}

// One Procrustes round: each frame fitted to `reference` and moved back into
// its pose; the new shape is each marker's mean over the frames seeing it,
// turned into the frames' mean pose (the normalised sum of their quaternions,
// the chordal L2 mean of the paper's Section 3.1), so that the next round's
// rotations average to the identity.
std::vector<Vec3> mean_shape(const Cluster& cluster, const std::vector<Vec3>& reference) {
  const std::size_t n = cluster.size(), frames = cluster.data.frames;
  const std::size_t blocks = (frames + kBlock - 1) / kBlock;
  std::vector<Vec3> block_sum(blocks * n, Vec3::Zero());
  std::vector<double> block_count(blocks * n, 0.0);
  std::vector<Eigen::Vector4d> block_quat(blocks, Eigen::Vector4d::Zero());
#pragma omp parallel if (frames >= kBlock)
  {
    std::vector<Vec3> pos(n);
    std::vector<std::uint8_t> seen(n);
#pragma omp for schedule(static)
    for (std::ptrdiff_t b = 0; b < static_cast<std::ptrdiff_t>(blocks); ++b) {
      Vec3* sum = &block_sum[static_cast<std::size_t>(b) * n];
      double* count = &block_count[static_cast<std::size_t>(b) * n];
      const std::size_t end = std::min(frames, (static_cast<std::size_t>(b) + 1) * kBlock);
      for (std::size_t f = static_cast<std::size_t>(b) * kBlock; f < end; ++f) {
        cluster.gather(f, pos.data(), seen.data());
        Quat r;
        double rms = 0.0;
        if (!fit_frame(reference.data(), pos.data(), seen.data(), n, r, rms)) continue;
        block_quat[static_cast<std::size_t>(b)] += r.coeffs();
        Vec3 pbar = Vec3::Zero(), ybar = Vec3::Zero();
        double m = 0.0;
        for (std::size_t k = 0; k < n; ++k) {
          if (!seen[k]) continue;
          pbar += reference[k];
          ybar += pos[k];
          m += 1.0;
        }
        pbar /= m;
        ybar /= m;
        const Quat back = r.conjugate();
        for (std::size_t k = 0; k < n; ++k) {
          if (!seen[k]) continue;
          sum[k] += back * (pos[k] - ybar) + pbar;
          count[k] += 1.0;
        }
      }
    }
  }
  std::vector<Vec3> shape(n, Vec3::Zero());
  std::vector<double> count(n, 0.0);
  Eigen::Vector4d quat_sum = Eigen::Vector4d::Zero();
  for (std::size_t b = 0; b < blocks; ++b) {
    quat_sum += block_quat[b];
    for (std::size_t k = 0; k < n; ++k) {
      shape[k] += block_sum[b * n + k];
      count[k] += block_count[b * n + k];
    }
  }
  for (std::size_t k = 0; k < n; ++k) shape[k] /= count[k];  // every marker is seen in frame 1
  shape = centred(shape);
  if (quat_sum.norm() > 0.0) {
    Quat mean_pose;
    mean_pose.coeffs() = quat_sum.normalized();
    for (Vec3& p : shape) p = mean_pose * p;
  }
  return shape;
}

}  // namespace

MarkerFit fit_markers(const MarkerTrajectories& data, const MarkerFitOptions& options) {
  const Cluster cluster{data, select_markers(data, options.markers)};
  const std::size_t n = cluster.size();
  MarkerFit out;
  for (std::size_t i : cluster.index) out.markers.push_back(data.labels[i]);
  out.marker_index = cluster.index;

  std::vector<Vec3> first(n);
  std::vector<std::uint8_t> seen(n);
  std::size_t f0 = 0;
  for (; f0 < data.frames; ++f0) {
    cluster.gather(f0, first.data(), seen.data());
    if (std::all_of(seen.begin(), seen.end(), [](std::uint8_t s) { return s != 0; })) break;
  }
  if (f0 == data.frames) throw std::invalid_argument(no_reference_message(cluster));
  first = centred(first);
  std::vector<Vec3> reference = first;
  if (options.reference == ReferenceShape::mean) {
    for (int it = 0; it < options.max_iterations; ++it) {
      const std::vector<Vec3> next = mean_shape(cluster, reference);
      double moved = 0.0;
      for (std::size_t k = 0; k < n; ++k) moved = std::max(moved, (next[k] - reference[k]).norm());
      reference = next;
      out.iterations = it + 1;
      if (moved <= options.tolerance_mm) break;
    }
  }
  out.reference = reference;

  // The fits, in parallel into per-frame slots, then the kept frames in order.
  std::vector<Quat> rotation(data.frames);  // Eigen's constructor leaves the memory untouched
  io::prefer_huge_pages(rotation.data(), rotation.size() * sizeof(Quat));
  std::vector<double> rms(data.frames);
  std::vector<std::uint8_t> ok(data.frames);
#pragma omp parallel if (data.frames >= kBlock)
  {
    std::vector<Vec3> pos(n);
    std::vector<std::uint8_t> vis(n);
#pragma omp for schedule(static)
    for (std::ptrdiff_t f = 0; f < static_cast<std::ptrdiff_t>(data.frames); ++f) {
      const auto i = static_cast<std::size_t>(f);
      cluster.gather(i, pos.data(), vis.data());
      ok[i] = fit_frame(reference.data(), pos.data(), vis.data(), n, rotation[i], rms[i]) ? 1 : 0;
    }
  }
  std::size_t kept = 0;
  out.frame.reserve(data.frames);
  for (std::size_t i = 0; i < data.frames; ++i) {
    if (!ok[i]) {
      ++out.dropped;
      continue;
    }
    rotation[kept] = rotation[i];
    rms[kept] = rms[i];
    out.frame.push_back(i);
    ++kept;
  }
  rotation.resize(kept);
  rms.resize(kept);
  out.set.rotations = std::move(rotation);
  out.rms_mm = std::move(rms);
  out.time.resize(kept);
  out.set.labels.resize(kept);
#pragma omp parallel for schedule(static) if (kept >= kBlock)
  for (std::ptrdiff_t j = 0; j < static_cast<std::ptrdiff_t>(kept); ++j) {
    const auto i = static_cast<std::size_t>(j);
    const std::size_t f = out.frame[i];
    const double t = f < data.time.size() ? data.time[f] : static_cast<double>(f);
    out.time[i] = t;
    char label[32];  // as printf's %.9g
    const std::to_chars_result r =
        std::to_chars(label, label + sizeof label, t, std::chars_format::general, 9);
    out.set.labels[i].assign(label, r.ptr);
  }
  if (out.set.rotations.empty())
    throw std::invalid_argument("no frame has 3 seen, non-collinear markers of the cluster");
  return out;
}

}  // namespace rotavg
