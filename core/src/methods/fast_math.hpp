// Branch-free kernels for the per-sample loops (vectorisable, no libm call).
#pragma once

#include <cstddef>
#include <limits>

namespace rotavg::detail {

// The rounding error of a unit vector v / |v| built from a relative
// quaternion whose vector part has norm sin(t/2) is about 4 eps / t, so a sum
// of w_i such vectors is known to no better than this, for inverse_sum =
// sum w_i / t_i (the geodesic median's optimality tests allow it).
inline double unit_sum_noise(double inverse_sum) {
  return 16.0 * std::numeric_limits<double>::epsilon() * inverse_sum;
}

// atan2(s, c) for s, c >= 0, in [0, pi/2], within 2 ulp: one reduction to
// |x| <= tan(pi/8) and a degree-9 least-squares polynomial in x^2 (fitted
// against long-double atan; max relative error 1.7e-16).
inline double atan2_nonneg(double s, double c) {
  constexpr double kTanPi8 = 0.41421356237309503;
  constexpr double kPi4 = 0.78539816339744831;
  constexpr double kPi2 = 1.5707963267948966;
  const bool swap = s > c;
  const double num = swap ? c : s, den = swap ? s : c;
  const double t = den > 0 ? num / den : 0.0;
  const bool big = t > kTanPi8;
  const double x = big ? (t - 1.0) / (t + 1.0) : t;
  const double z = x * x;
  double p = 0.021279826924663677;
  p = p * z - 0.04363352922173637;
  p = p * z + 0.05695112932005799;
  p = p * z - 0.06641868321041336;
  p = p * z + 0.07690190060726466;
  p = p * z - 0.0909079414350156;
  p = p * z + 0.11111107318925746;
  p = p * z - 0.14285714216269127;
  p = p * z + 0.19999999999411214;
  p = p * z - 0.3333333333333185;
  double r = x + x * z * p;
  r = big ? r + kPi4 : r;
  return swap ? kPi2 - r : r;
}

// Principal log of a canonical unit quaternion (w >= 0, |vec|^2 = s2): the
// rotation vector is log_factor(w, s2) * vec, the angle log_factor * |vec|.
// Half-angle identity: t = |vec| / (1 + w) = tan(angle / 4) lies in [0, 1] and
// angle = 4 atan(t), so factor = 4 (atan(t) / t) / (1 + w) needs one division
// and no square root, and is exact at angle 0 (factor 2) and pi (factor pi).
// atan(t) / t is a polynomial in x = 2 t^2 - 1 (tools/fit-log-polynomial.py:
// degree 19, max relative error 1.5e-16).
inline constexpr double kLogFactorCoeffs[] = {
    -3.7911007666480145e-11, 1.1639955665998514e-10, -1.7826007336907423e-10, 5.830517180172023e-10,
    -2.2685209266626316e-09, 7.2355111763178215e-09, -2.280584943115116e-08,  7.3839477645124e-08,
    -2.407998766357222e-07,  7.899115071928128e-07,  -2.614072596164932e-06,  8.74492601320013e-06,
    -2.9650040741209006e-05, 0.00010227656307048516, -0.00036098208705202003, 0.0013155859494772622,
    -0.005030863660250188,   0.02085185120711272,    -0.10187654235021819,    0.8704197513671031,
};

// Horner's rule, unrolled at compile time (19 steps exceed GCC's full-unroll limit).
template <std::size_t K = 1>
inline double log_factor_horner(double x, double p) {
  if constexpr (K == sizeof(kLogFactorCoeffs) / sizeof(kLogFactorCoeffs[0])) {
    return p;
  } else {
    return log_factor_horner<K + 1>(x, p * x + kLogFactorCoeffs[K]);
  }
}

inline double log_factor(double w, double s2) {
  const double d = 1.0 / (1.0 + w);
  const double x = 2.0 * s2 * d * d - 1.0;
  return 4.0 * d * log_factor_horner(x, kLogFactorCoeffs[0]);
}

}  // namespace rotavg::detail
