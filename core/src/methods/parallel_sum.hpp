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

// The same reduction for a kernel that takes a whole range: body(begin, end)
// returns the partial sum of [begin, end). Each thread gets one contiguous
// block, so the result is deterministic for a given thread count.
template <class Acc, class Body>
Acc parallel_block_sum(std::size_t n, const Acc& zero, Body body) {
  if (n < kParallelThreshold || omp_get_max_threads() < 2) return body(std::size_t{0}, n);
  const int threads = omp_get_max_threads();
  std::vector<Acc> parts(static_cast<std::size_t>(threads), zero);
#pragma omp parallel num_threads(threads)
  {
    const auto t = static_cast<std::size_t>(omp_get_thread_num());
    const auto count = static_cast<std::size_t>(omp_get_num_threads());
    parts[t] = body(n * t / count, n * (t + 1) / count);
  }
  Acc total = zero;
  for (const Acc& p : parts) total += p;
  return total;
}

}  // namespace rotavg::detail
