// Which build of the per-sample kernels (moments.cpp, rotvec_sum.cpp) runs:
// the baseline x86-64 one or the x86-64-v3 (AVX2) one. They compute the same
// bits — the lanes are fixed in the source and the whole project is compiled
// with -ffp-contract=off, so AVX2 brings width, never a fused multiply-add —
// so the choice is speed only. ROTAVG_KERNELS=baseline in the environment
// picks the baseline build on any machine (to check that claim, or to rule
// the kernels out when results are in doubt).
#pragma once

#if defined(__x86_64__) && defined(__GNUC__)
#define ROTAVG_HAVE_AVX2_KERNELS 1
// For the AVX2 build of a kernel; the loop it inlines is compiled for it.
#define ROTAVG_TARGET_AVX2 __attribute__((target("arch=x86-64-v3")))
#else
#define ROTAVG_HAVE_AVX2_KERNELS 0
#endif

namespace rotavg::detail {

enum class Kernels { baseline, avx2 };

// Whether this processor runs the AVX2 build (AVX2, FMA, BMI2 …: x86-64-v3).
bool avx2_kernels_available();

// The build in use: AVX2 where available unless ROTAVG_KERNELS=baseline.
Kernels active_kernels();

// For tests and benchmarks: force one build (avx2 only where available;
// returns false and changes nothing otherwise).
bool set_active_kernels(Kernels kernels);

}  // namespace rotavg::detail
