/* bench_util.h: what the planner benchmarks share (statistics of timings,
 * the BENCH_DUMP files of missed targets). */
#ifndef TDCR_BENCH_UTIL_H
#define TDCR_BENCH_UTIL_H

#include <math.h>
#include <stdio.h>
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

/* BENCH_DUMP=DIR: DIR/NAME opened for writing (a missed target's goal, to
 * re-plan it with lockplan plan); NULL when unset or not writable. */
static inline FILE* bench_dump_open(const char* name) {
  const char* dir = getenv("BENCH_DUMP");
  if (!dir) return NULL;
  char path[1024];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  return fopen(path, "w");
}

#endif
