// The second moment of the quaternions, sum w_i q_i q_i^T: one pass over the
// data that serves eu-svd and eu-pd (R is quadratic in q, so sum w_i R_i
// follows from it exactly) and the check that the set has a meaningful mean.
#pragma once

#include <Eigen/Core>

#include "rotavg/core/rotation_set.hpp"

namespace rotavg::detail {

struct QuatMoments {
  // Upper triangle of sum w_i q_i q_i^T, q = (w, x, y, z).
  double ww = 0, wx = 0, wy = 0, wz = 0, xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
  double sum_w = 0;   // sum w_i
  double sum_w2 = 0;  // sum w_i^2, for the effective sample size
  QuatMoments& operator+=(const QuatMoments& o) {
    ww += o.ww, wx += o.wx, wy += o.wy, wz += o.wz, xx += o.xx, xy += o.xy, xz += o.xz;
    yy += o.yy, yz += o.yz, zz += o.zz, sum_w += o.sum_w, sum_w2 += o.sum_w2;
    return *this;
  }
  // sum w_i q_i q_i^T / sum w_i, rows and columns in the order w, x, y, z.
  Eigen::Matrix4d scatter() const;
  // Kish's effective sample size (sum w)^2 / sum w^2.
  double effective_count() const { return sum_w * sum_w / sum_w2; }
};

QuatMoments quaternion_moments(const RotationSet& set);

// The weighted arithmetic mean of the rotation matrices, sum w_i R_i / sum w_i.
Mat3 arithmetic_mean_matrix(const QuatMoments& m);

}  // namespace rotavg::detail
