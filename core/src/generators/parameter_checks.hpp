// The range checks behind the generators' validate() functions: each throws
// GeneratorParameterError with the parameter's name, its value and the range.
#pragma once

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "rotavg/core/generators.hpp"

namespace rotavg::detail {

// The shortest text that reads back as exactly v, as `rotavg generate` writes its values.
inline std::string number_text(double v) {
  char buf[32];
  for (int digits = 15; digits <= 17; ++digits) {
    std::snprintf(buf, sizeof buf, "%.*g", digits, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

inline std::string vec_text(const Vec3& v) {
  return number_text(v.x()) + "," + number_text(v.y()) + "," + number_text(v.z());
}

class ParameterChecks {
 public:
  explicit ParameterChecks(const char* generator) : generator_(generator) {}

  void count(const char* name, int n) const {
    if (n < 1 || n > kMaxGeneratedCount)
      fail(name, std::to_string(n),
           "must be a whole number from 1 to " + std::to_string(kMaxGeneratedCount));
  }
  void angle(const char* name, double v) const {
    if (!(std::abs(v) <= kMaxGeneratorAngle))  // also NaN
      fail(name, number_text(v),
           std::string("must be a finite angle with |") + name +
               "| <= " + number_text(kMaxGeneratorAngle) + " rad");
  }
  // v in [lo, hi], or (lo, hi] when `above`.
  void within(const char* name, double v, double lo, double hi, const char* unit,
              bool above = false) const {
    if (above ? v > lo && v <= hi : v >= lo && v <= hi) return;
    fail(name, number_text(v),
         std::string("must be finite, ") + (above ? "above " : "from ") + number_text(lo) +
             (above ? " and at most " : " to ") + number_text(hi) + (*unit ? " " : "") + unit);
  }
  // Every component finite with |c| <= limit, and (min_length > 0) the length at least that.
  void vec(const char* name, const Vec3& v, double limit, double min_length,
           const char* unit) const {
    const bool bounded = v.cwiseAbs().maxCoeff() <= limit && v.allFinite();
    if (bounded && v.norm() >= min_length) return;
    std::string need = "must be three finite numbers with |x|, |y|, |z| <= " + number_text(limit) +
                       (*unit ? " " : "") + unit;
    if (min_length > 0) need += ", of length at least " + number_text(min_length);
    fail(name, vec_text(v), need);
  }

 private:
  [[noreturn]] void fail(const char* name, const std::string& value,
                         const std::string& requirement) const {
    throw GeneratorParameterError(generator_, name, value, requirement);
  }
  const char* generator_;
};

}  // namespace rotavg::detail
