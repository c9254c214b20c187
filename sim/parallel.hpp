#pragma once
// Loops over particles, pairs and bonds. Short loops run inline: even an OpenMP region with a
// false `if` clause builds a team (malloc, futex), which costs more than a small system's step.
// Static scheduling over index ranges keeps every result independent of the thread count.
#include <omp.h>

#include <algorithm>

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

}  // namespace sim
