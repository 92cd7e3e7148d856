// Deterministic parallel reduction over samples: each thread accumulates a
// private partial sum over a static block, partials are added in order.
#pragma once

#include <omp.h>

#include <cstddef>
#include <vector>

namespace rotavg::detail {

// Below this many samples the threads cost more than they save.
constexpr std::size_t kParallelThreshold = 32768;

template <class Acc, class Body>
Acc parallel_sum(std::size_t n, const Acc& zero, Body body) {
  if (n < kParallelThreshold || omp_get_max_threads() < 2) {
    Acc acc = zero;
    for (std::size_t i = 0; i < n; ++i) body(i, acc);
    return acc;
  }
  const int threads = omp_get_max_threads();
  std::vector<Acc> parts(static_cast<std::size_t>(threads), zero);
  const long long count = static_cast<long long>(n);
#pragma omp parallel num_threads(threads)
  {
    // A private accumulator on each thread's stack: partials written next to
    // each other in `parts` would share cache lines on every update.
    Acc acc = zero;
#pragma omp for schedule(static) nowait
    for (long long i = 0; i < count; ++i) body(static_cast<std::size_t>(i), acc);
    parts[static_cast<std::size_t>(omp_get_thread_num())] = acc;
  }
  Acc total = zero;
  for (const Acc& p : parts) total += p;
  return total;
}

}  // namespace rotavg::detail
