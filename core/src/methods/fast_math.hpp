// Branch-free kernels for the per-sample loops (vectorisable, no libm call).
#pragma once

namespace rotavg::detail {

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

}  // namespace rotavg::detail
