/* bench_util.h: what the planner benchmarks share (statistics of timings). */
#ifndef TDCR_BENCH_UTIL_H
#define TDCR_BENCH_UTIL_H

#include <math.h>
#include <stdlib.h>

static inline int bench_cmp_double(const void* x, const void* y) {
  double a = *(const double*)x, b = *(const double*)y;
  return (a > b) - (a < b);
}

/* The q-quantile (nearest rank) of v[0..n-1], sorting v; NaN when n = 0. */
static inline double bench_quantile(double* v, int n, double q) {
  if (n == 0) return (double)NAN;
  qsort(v, (size_t)n, sizeof v[0], bench_cmp_double);
  return v[(int)floor(q * (n - 1) + 0.5)];
}

#endif
