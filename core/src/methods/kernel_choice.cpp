#include "methods/kernel_choice.hpp"

#include <atomic>
#include <cstdlib>
#include <cstring>

namespace rotavg::detail {
namespace {

Kernels initial_choice() {
  const char* env = std::getenv("ROTAVG_KERNELS");
  if (env && std::strcmp(env, "baseline") == 0) return Kernels::baseline;
  return avx2_kernels_available() ? Kernels::avx2 : Kernels::baseline;
}

std::atomic<Kernels>& choice() {
  static std::atomic<Kernels> c{initial_choice()};
  return c;
}

}  // namespace

bool avx2_kernels_available() {
#if ROTAVG_HAVE_AVX2_KERNELS
#if defined(__clang__)
  // Clang (14) knows no ISA levels here: x86-64-v3's defining features.
  static const bool available = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
                                __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2");
#else
  static const bool available = __builtin_cpu_supports("x86-64-v3");
#endif
  return available;
#else
  return false;
#endif
}

Kernels active_kernels() { return choice().load(std::memory_order_relaxed); }

bool set_active_kernels(Kernels kernels) {
  if (kernels == Kernels::avx2 && !avx2_kernels_available()) return false;
  choice().store(kernels, std::memory_order_relaxed);
  return true;
}

}  // namespace rotavg::detail
