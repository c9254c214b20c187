#pragma once
// Loops over particles, pairs and bonds. Short loops run inline: even an OpenMP region with a
// false `if` clause builds a team (malloc, futex), which costs more than a small system's step.
// Static scheduling over index ranges keeps every result independent of the thread count.
#include <omp.h>

#include <algorithm>
#include <utility>

#include "sim/types.hpp"

namespace sim {

template <class F>
inline void parallel_for(long n, F&& f) {
  if (n <= kParallelMin || omp_get_max_threads() == 1) {
    for (long i = 0; i < n; ++i) f(i);
    return;
  }
#pragma omp parallel for schedule(static)
  for (long i = 0; i < n; ++i) f(i);
}

// The items [0, n) in one contiguous range per thread, f(begin, end), every boundary but n a
// multiple of `align`: for kernels that take several items at once and whose items cost alike
// (the bonds). A split into many fixed ranges left one thread a range more than the other at
// every step's end (13 against 12 of the bending stem's 25 ranges of 256 bonds); handing the
// ranges out as threads came free was slower still (94-100 against 59-61 ns per particle-step
// on 2 threads, 2026-12-18): the bond outputs the gather reads were then written by the other
// core. The results do not depend on the thread count as long as an item's result does not
// depend on where its range starts (the bond kernel's tail runs its scalar build: the same bits).
template <class F>
inline void parallel_for_split(long n, long align, F&& f) {
  if (n <= kParallelMin || omp_get_max_threads() == 1) {
    f(0L, n);
    return;
  }
#pragma omp parallel
  {
    const long threads = omp_get_num_threads(), t = omp_get_thread_num();
    const long blocks = (n + align - 1) / align;
    f(std::min(n, blocks * t / threads * align), std::min(n, blocks * (t + 1) / threads * align));
  }
}

// For loops whose items differ widely in cost (mesh queries).
template <class F>
inline void parallel_for_dynamic(long n, long min_items, F&& f) {
  if (n <= min_items || omp_get_max_threads() == 1) {
    for (long i = 0; i < n; ++i) f(i);
    return;
  }
#pragma omp parallel for schedule(dynamic, 16)
  for (long i = 0; i < n; ++i) f(i);
}

template <class F>
inline double parallel_max(long n, F&& f) {
  double m = 0;
  if (n <= kParallelMin || omp_get_max_threads() == 1) {
    for (long i = 0; i < n; ++i) m = std::max(m, f(i));
    return m;
  }
#pragma omp parallel for schedule(static) reduction(max : m)
  for (long i = 0; i < n; ++i) m = std::max(m, f(i));
  return m;
}

// The largest values of the two parts of f(i) = {a, b} over [0, n) (each part's own maximum).
template <class F>
inline std::pair<double, double> parallel_max2(long n, F&& f) {
  double ma = 0, mb = 0;
  if (n <= kParallelMin || omp_get_max_threads() == 1) {
    for (long i = 0; i < n; ++i) {
      const auto [a, b] = f(i);
      ma = std::max(ma, a);
      mb = std::max(mb, b);
    }
    return {ma, mb};
  }
#pragma omp parallel for schedule(static) reduction(max : ma, mb)
  for (long i = 0; i < n; ++i) {
    const auto [a, b] = f(i);
    ma = std::max(ma, a);
    mb = std::max(mb, b);
  }
  return {ma, mb};
}

}  // namespace sim
