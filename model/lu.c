/* lu.c: dense LU factorisation with partial pivoting, in place, row-major,
 * without allocation (tdcr_math.h), the one used by every module.
 *
 * Why not gsl_linalg_LU_decomp: in GSL 2.7 it allocates and frees a pivot
 * workspace on every call (measured: 3 mallocs per call), and the solve loop
 * must not allocate (STYLE.md, section 4). For the 16-600 unknowns of this
 * model a plain right-looking elimination is also faster than GSL's
 * recursive version over the reference CBLAS.
 */
#include <math.h>

#include "model_internal.h"
#include "tdcr_math.h"

/* The elimination's row update is the planner's largest single cost (a
 * third of a plan's instructions with 8 mechanisms, 72 unknowns). Baseline
 * x86-64 vectorises it two doubles wide; an AVX2 clone, chosen at load time
 * where the processor has it, does four. Without FMA (a separate target
 * feature, not enabled here) each element is still one multiply and one
 * subtract, rounded as before: the factors are the same bits either way.
 * Not under the sanitizers, whose run-time starts after ifunc resolvers. */
#if defined(__x86_64__) && defined(__has_attribute) && !defined(__SANITIZE_ADDRESS__)
#if __has_attribute(target_clones)
#define LU_CLONES __attribute__((target_clones("avx2", "default")))
#endif
#endif
#ifndef LU_CLONES
#define LU_CLONES
#endif

LU_CLONES int tdcr_lu_factor(double* A, int n, int* piv) {
  for (int k = 0; k < n; k++) {
    int p = k;
    double best = fabs(A[k * n + k]);
    for (int i = k + 1; i < n; i++)
      if (fabs(A[i * n + k]) > best) {
        best = fabs(A[i * n + k]);
        p = i;
      }
    piv[k] = p;
    if (!(best > 0.0) || !isfinite(best)) return -1; /* singular or not finite */
    if (p != k)
      for (int j = 0; j < n; j++) {
        double t = A[k * n + j];
        A[k * n + j] = A[p * n + j];
        A[p * n + j] = t;
      }
    double inv = 1.0 / A[k * n + k];
    const double* prow = A + k * n;
    for (int i = k + 1; i < n; i++) {
      double* row = A + i * n;
      double l = row[k] * inv;
      row[k] = l;
      if (l == 0.0) continue; /* sparse J: most rows below the pivot are zero */
      for (int j = k + 1; j < n; j++) row[j] -= l * prow[j];
    }
  }
  return 0;
}

/* sum_j a[j] b[j], j < n, in four interleaved partial sums: a single sum
 * is a chain of dependent additions (about four cycles each) that the
 * compiler may not reorder, and it made the back-substitution of a warm
 * step cost as much as a residual. */
static inline double dot(const double* a, const double* b, int n) {
  double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
  int j = 0;
  for (; j + 4 <= n; j += 4) {
    s0 += a[j] * b[j];
    s1 += a[j + 1] * b[j + 1];
    s2 += a[j + 2] * b[j + 2];
    s3 += a[j + 3] * b[j + 3];
  }
  for (; j < n; j++) s0 += a[j] * b[j];
  return (s0 + s1) + (s2 + s3);
}

void tdcr_lu_solve(const double* LU, int n, const int* piv, double* b) {
  /* rows were swapped whole (multipliers included), so the permutation is
   * applied to b first, then L y = P b and U x = y */
  for (int k = 0; k < n; k++) {
    int p = piv[k];
    if (p != k) {
      double t = b[k];
      b[k] = b[p];
      b[p] = t;
    }
  }
  for (int i = 1; i < n; i++) b[i] -= dot(LU + i * n, b, i);
  for (int i = n - 1; i >= 0; i--) {
    /* the reciprocal does not depend on b, so the core computes it ahead
       instead of dividing at the end of each row's chain */
    double rd = 1.0 / LU[i * n + i];
    b[i] = (b[i] - dot(LU + i * n + i + 1, b + i + 1, n - 1 - i)) * rd;
  }
}
