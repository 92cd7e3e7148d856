// A joint's rotations from two cluster fits: R_p^T R_c per frame both fitted,
// relative to the joint's mean or first pose.
#include <cmath>
#include <stdexcept>

#include "rotavg/core/markers.hpp"

namespace rotavg {

MarkerFit relative_fit(const MarkerFit& parent, const MarkerFit& child, ReferenceShape reference,
                       std::size_t frames) {
  MarkerFit out;
  out.markers = child.markers;
  out.marker_index = child.marker_index;
  out.reference = child.reference;
  out.iterations = child.iterations;
  std::size_t p = 0;
  for (std::size_t c = 0; c < child.frame.size(); ++c) {  // both lists ascend
    while (p < parent.frame.size() && parent.frame[p] < child.frame[c]) ++p;
    if (p == parent.frame.size()) break;
    if (parent.frame[p] != child.frame[c]) continue;
    out.set.rotations.push_back(parent.set.rotations[p].conjugate() * child.set.rotations[c]);
    out.set.labels.push_back(child.set.labels[c]);
    out.time.push_back(child.time[c]);
    out.frame.push_back(child.frame[c]);
    out.rms_mm.push_back(std::hypot(child.rms_mm[c], parent.rms_mm[p]));
  }
  if (out.set.rotations.empty())
    throw std::invalid_argument(
        "--relative-to: no frame is fitted in both clusters (the joint has no rotation)");
  out.dropped = frames - out.frame.size();
  // The joint's reference pose: its first frame, or the chordal L2 mean (the
  // normalised sum of sign-aligned quaternions, Sharf et al. 2010, Section 3.1).
  Quat ref = out.set.rotations.front();
  if (reference == ReferenceShape::mean) {
    Eigen::Vector4d sum = Eigen::Vector4d::Zero();
    for (const Quat& q : out.set.rotations) {
      const double sign = q.coeffs().dot(ref.coeffs()) < 0.0 ? -1.0 : 1.0;
      sum += sign * q.coeffs();
    }
    ref = Quat(sum.normalized());
  }
  const Quat to_ref = ref.conjugate();
  for (Quat& q : out.set.rotations) q = (q * to_ref).normalized();
  return out;
}

}  // namespace rotavg
