// Portable normal deviates: only IEEE arithmetic, sqrt and log on raw
// mt19937_64 output, unlike std::normal_distribution whose algorithm varies.
#include <cmath>

#include "rotavg/core/generators.hpp"

namespace rotavg {

double NormalSampler::uniform() {
  return static_cast<double>(rng_() >> 11) * 0x1.0p-53;  // 53 random bits
}

double NormalSampler::operator()() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // Marsaglia's polar method: two deviates per accepted point in the unit disc.
  for (;;) {
    const double u = 2.0 * uniform() - 1.0;
    const double v = 2.0 * uniform() - 1.0;
    const double s = u * u + v * v;
    if (s <= 0.0 || s >= 1.0) continue;
    const double m = std::sqrt(-2.0 * std::log(s) / s);
    spare_ = v * m;
    has_spare_ = true;
    return u * m;
  }
}

}  // namespace rotavg
