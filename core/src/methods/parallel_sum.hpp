// Reductions over samples in a fixed order: the samples are cut into blocks
// of kBlock, each block is summed on its own (by whichever thread), and the
// block sums are added pairwise in a fixed tree. The result is therefore the
// same bits for any thread count, and its rounding error grows with
// sqrt(kBlock) + log2(n / kBlock) instead of n (Higham, "Accuracy and
// Stability of Numerical Algorithms", 2nd ed., Sec. 4.2), so sums of 10^6
// samples keep a mean to 1e-15.
#pragma once

#include <omp.h>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace rotavg::detail {

// Below this many samples the threads cost more than they save.
constexpr std::size_t kParallelThreshold = 32768;
// Samples per block: large enough that the per-block work hides the cost of
// storing its sum, small enough for the accuracy above.
constexpr std::size_t kBlock = 2048;

// The sum of parts[begin, end), halves first.
template <class Acc>
Acc pairwise_total(const std::vector<Acc>& parts, std::size_t begin, std::size_t end) {
  if (end - begin == 1) return parts[begin];
  const std::size_t mid = begin + (end - begin) / 2;
  Acc left = pairwise_total(parts, begin, mid);
  left += pairwise_total(parts, mid, end);
  return left;
}

// body(begin, end) returns the sum over samples [begin, end).
template <class Acc, class Body>
Acc blocked_sum(std::size_t n, const Acc& zero, Body body) {
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
  if (blocks <= 1) return body(std::size_t{0}, n);
  std::vector<Acc> parts(blocks, zero);
  const long long count = static_cast<long long>(blocks);
#pragma omp parallel for schedule(static) if (n >= kParallelThreshold && omp_get_max_threads() > 1)
  for (long long b = 0; b < count; ++b) {
    const std::size_t begin = static_cast<std::size_t>(b) * kBlock;
    parts[static_cast<std::size_t>(b)] = body(begin, std::min(n, begin + kBlock));
  }
  return pairwise_total(parts, 0, blocks);
}

// body(i, acc) adds sample i to acc.
template <class Acc, class Body>
Acc parallel_sum(std::size_t n, const Acc& zero, Body body) {
  return blocked_sum(n, zero, [&](std::size_t begin, std::size_t end) {
    Acc acc = zero;
    for (std::size_t i = begin; i < end; ++i) body(i, acc);
    return acc;
  });
}

// The same for a kernel that sums a whole range itself: body(begin, end).
template <class Acc, class Body>
Acc parallel_block_sum(std::size_t n, const Acc& zero, Body body) {
  return blocked_sum(n, zero, body);
}

}  // namespace rotavg::detail
