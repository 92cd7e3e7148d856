// π and degree conversion: the one home of these constants (C++17 has no
// std::numbers, and M_PI is a POSIX extension).
#pragma once

namespace rotavg {

inline constexpr double kPi = 3.141592653589793238462643383279502884;
inline constexpr double kDegPerRad = 180.0 / kPi;
inline constexpr double kRadPerDeg = kPi / 180.0;

inline constexpr double to_degrees(double rad) { return rad * kDegPerRad; }
inline constexpr double to_radians(double deg) { return deg * kRadPerDeg; }

}  // namespace rotavg
