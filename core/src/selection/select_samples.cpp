// select_samples: one pass over the set deciding each sample, then the kept
// rows copied into the subset (no allocation per sample).
#include <memory>
#include <stdexcept>
#include <string>

#include "rotavg/core/axis_trust.hpp"
#include "rotavg/core/methods.hpp"
#include "rotavg/core/selection.hpp"

namespace rotavg {
namespace {

// The sign of twist_angle(q, axis) without its atan2 (10^6 samples in a few
// ms): the angle is 2 atan2(s, w) wrapped into (-pi, pi], so for w != 0 it
// has the sign of s*w, and for w == 0, s != 0 it is pi (positive).
int twist_sign(const Quat& q, const Vec3& axis) {
  const double s = q.vec().dot(axis);
  const double w = q.w();
  if (s == 0.0) return 0;
  if (w == 0.0) return 1;
  return (s > 0.0) == (w > 0.0) ? 1 : -1;
}

void check_fits(const RotationSet& set, const SampleSelection& sel) {
  const std::size_t n = set.size();
  if (sel.rows && sel.rows->begin >= n)
    throw std::invalid_argument("--rows " + std::to_string(sel.rows->begin) + ":" +
                                (sel.rows->end ? std::to_string(*sel.rows->end) : "") +
                                ": past the end (the set has " + std::to_string(n) +
                                " samples, rows 0 to " + std::to_string(n - 1) + ")");
  if (sel.rows && sel.rows->end && *sel.rows->end > n)
    throw std::invalid_argument("--rows " + std::to_string(sel.rows->begin) + ":" +
                                std::to_string(*sel.rows->end) + ": past the end (the set has " +
                                std::to_string(n) + " samples: the end can be at most " +
                                std::to_string(n) + ")");
  if (!sel.excluded.empty() && sel.excluded.size() != n)
    throw std::invalid_argument("the exclusion mask has " + std::to_string(sel.excluded.size()) +
                                " flags for " + std::to_string(n) + " samples");
  if (!set.times.empty() && set.times.size() != n)
    throw std::invalid_argument("the set has a different number of times and rotations");
}

// Whether sample i (of the rows) is in the time range, when there is one.
bool in_time(const RotationSet& set, const SampleSelection& sel, std::size_t i) {
  if (!sel.time) return true;
  const double t = set.time(i);
  return t >= sel.time->from && t <= sel.time->to;
}

// The kept samples of `rows` [begin, end) and the time range, excluded ones left out.
RotationSet rows_and_time(const RotationSet& set, const SampleSelection& sel, std::size_t begin,
                          std::size_t end) {
  RotationSet part;
  for (std::size_t i = begin; i < end; ++i) {
    if ((!sel.excluded.empty() && sel.excluded[i]) || !in_time(set, sel, i)) continue;
    part.rotations.push_back(set.rotations[i]);
    if (set.weighted()) part.weights.push_back(set.weights[i]);
  }
  return part;
}

// The axis of the angle test: given, or the method's average over the rows and times.
Vec3 resolve_axis(const RotationSet& set, const SampleSelection& sel, std::size_t begin,
                  std::size_t end) {
  const AngleAbout& a = *sel.angle;
  if (a.axis) return *a.axis;
  const std::string what = "--angle-about " + a.method;
  const RotationSet part = rows_and_time(set, sel, begin, end);
  if (part.size() == 0)
    throw std::invalid_argument(what + ": no sample in the rows and time range to average");
  const MethodResult r = average(a.method, part);
  if (r.status == Status::failed)
    throw std::invalid_argument(what + ": the average failed (" + r.message + ")");
  if (r.axis_only) return *r.axis_only;  // hinge-axis: the axis of the swing
  if (const AxisTrust t = axis_trust(r, part); !t.defined)
    throw std::invalid_argument(what + ": " + undefined_axis_caveat(t) +
                                " (--angle-about hinge-axis), or give the direction X,Y,Z");
  const AxisAngle aa = axis_angle_from_quat(r.rotation);
  // Below this the axis of the average is rounding noise, not a direction.
  if (!(aa.angle > 1e-12))
    throw std::invalid_argument(what +
                                ": the average is the identity, whose axis is undefined; give "
                                "the direction X,Y,Z");
  return aa.axis;
}

// Each array in a loop of its own: no branch per sample.
template <typename T>
std::vector<T> gather(const std::vector<T>& from, const std::vector<std::size_t>& index) {
  std::vector<T> out;
  if (from.empty()) return out;
  out.resize(index.size());
  for (std::size_t k = 0; k < index.size(); ++k) out[k] = from[index[k]];
  return out;
}

void copy_kept(const RotationSet& set, SelectionResult& r) {
  r.subset.rotations = gather(set.rotations, r.index);
  r.subset.weights = gather(set.weights, r.index);
  r.subset.labels = gather(set.labels, r.index);
  r.subset.times = gather(set.times, r.index);
}

}  // namespace

SelectionResult select_samples(const RotationSet& set, const SampleSelection& sel) {
  check_fits(set, sel);
  const std::size_t n = set.size();
  const std::size_t begin = sel.rows ? sel.rows->begin : 0;
  const std::size_t end = sel.rows && sel.rows->end ? *sel.rows->end : n;
  SelectionResult r;
  if (sel.angle) r.axis = resolve_axis(set, sel, begin, end);
  const int want = sel.angle && sel.angle->sign == AngleSign::negative ? -1 : 1;
  const bool have_mask = !sel.excluded.empty();
  // Kept rows are written without a branch into storage that is not
  // initialised (its pages are touched only as far as rows are kept): a
  // random sign per sample would otherwise mispredict half the time.
  const std::unique_ptr<std::size_t[]> kept(new std::size_t[n + 1]);
  std::size_t k = 0;
  for (std::size_t i = 0; i < n; ++i) {
    bool chosen = i >= begin && i < end && in_time(set, sel, i);
    if (chosen && r.axis) chosen = twist_sign(set.rotations[i], *r.axis) == want;
    kept[k] = i;
    k += (chosen != sel.invert) && !(have_mask && sel.excluded[i]);
  }
  r.index.assign(kept.get(), kept.get() + k);
  r.description = describe_selection(sel, set, r.axis);
  if (r.index.empty())
    throw std::invalid_argument("the selection keeps no sample of " + std::to_string(n) + " (" +
                                r.description + "): nothing to average");
  copy_kept(set, r);
  return r;
}

}  // namespace rotavg
