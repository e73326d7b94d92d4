/* util.c: small helpers of the planner: messages, a clock, the seeded
 * random numbers (splitmix64, so a plan never depends on rand() or on
 * another library's generator) and a dense LU for the sensitivities (GSL
 * is private to the model). */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>
#include <time.h>

#include "planner_internal.h"

tdcr_status planner_errf(char* err, size_t err_sz, const char* fmt, ...) {
  if (err && err_sz > 0) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, err_sz, fmt, ap);
    va_end(ap);
  }
  return TDCR_EINVAL;
}

double planner_norm3(const double v[3]) {
  return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

void planner_sort_ints(int* v, int n) {
  for (int i = 1; i < n; i++)
    for (int j = i; j > 0 && v[j - 1] > v[j]; j--) {
      int t = v[j];
      v[j] = v[j - 1];
      v[j - 1] = t;
    }
}

double planner_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void planner_rng_seed(planner_rng* g, unsigned long seed) {
  g->s = 0x9E3779B97F4A7C15ull ^ (uint64_t)seed;
}

double planner_rng_uniform(planner_rng* g) {
  uint64_t z = (g->s += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return (double)(z >> 11) * (1.0 / 9007199254740992.0);
}

int planner_lu_factor(double* A, int n, int* piv) {
  for (int k = 0; k < n; k++) {
    int p = k;
    double best = fabs(A[k * n + k]);
    for (int i = k + 1; i < n; i++)
      if (fabs(A[i * n + k]) > best) {
        best = fabs(A[i * n + k]);
        p = i;
      }
    if (!(best > 0.0) || !isfinite(best)) return -1;
    piv[k] = p;
    if (p != k)
      for (int j = 0; j < n; j++) {
        double t = A[k * n + j];
        A[k * n + j] = A[p * n + j];
        A[p * n + j] = t;
      }
    double inv = 1.0 / A[k * n + k];
    for (int i = k + 1; i < n; i++) {
      double m = A[i * n + k] *= inv;
      if (m == 0.0) continue;
      for (int j = k + 1; j < n; j++) A[i * n + j] -= m * A[k * n + j];
    }
  }
  return 0;
}

void planner_lu_solve(const double* LU, int n, const int* piv, double* b) {
  /* rows were swapped whole (multipliers included), so the permutation is
   * applied to b first, then L and U */
  for (int k = 0; k < n; k++)
    if (piv[k] != k) {
      double t = b[k];
      b[k] = b[piv[k]];
      b[piv[k]] = t;
    }
  for (int i = 1; i < n; i++) {
    double s = b[i];
    for (int j = 0; j < i; j++) s -= LU[i * n + j] * b[j];
    b[i] = s;
  }
  for (int i = n - 1; i >= 0; i--) {
    double s = b[i];
    for (int j = i + 1; j < n; j++) s -= LU[i * n + j] * b[j];
    b[i] = s / LU[i * n + i];
  }
}
