/* study_design.c: a study's designs, computed from their index (never
 * all made up front), their robots, and the study's size: below every
 * other file of the study (they call it; it calls none of them).
 *
 * `designs: {every: 3}` on a 512-disk robot is C(513, 3) = 22,369,536
 * designs; made up front they took 0.8 GB and a minute before the first
 * plan. Design i is the listed placements first, then the i-th k-subset
 * of disks 0..n in lexicographic order (combinatorial unranking), passing
 * over the subsets that are listed placements (their ranks are kept,
 * ascending). Its robot is made per plan and destroyed after it.
 */
#include <stdlib.h>
#include <string.h>

#include "study_internal.h"

long tdcr_study_size(const tdcr_study* s) {
  long n = (long)s->n_design * s->n_target * s->n_objective;
  return s->limit > 0 && s->limit < n ? s->limit : n;
}

/* The base robot with its locking mechanisms on the disks lock[0..n-1]. */
tdcr_robot* study_design_robot(const tdcr_robot* base, const int* lock, int n) {
  tdcr_robot* r = tdcr_robot_copy(base);
  int* disks = malloc((size_t)n * sizeof *disks);
  if (!r || !disks) goto fail;
  memcpy(disks, lock, (size_t)n * sizeof *disks);
  free(r->lock_disk);
  r->lock_disk = disks;
  r->n_lock = n;
  if (tdcr_robot_finalize(r, NULL, 0)) {
    disks = NULL; /* owned by r now */
    goto fail;
  }
  return r;
fail:
  if (!r || r->lock_disk != disks) free(disks);
  tdcr_robot_destroy(r);
  return NULL;
}

/* C(m, j), exact while it fits a long (the callers' values are at most the
 * number of k-subsets, checked below INT_MAX when the file is read) */
static long binom(int m, int j) {
  if (j < 0 || j > m) return 0;
  if (j > m - j) j = m - j;
  long c = 1;
  for (int t = 1; t <= j; t++) c = c * (m - j + t) / t;
  return c;
}

/* the r-th k-subset of 0..N-1 (lexicographic) */
static void unrank(long r, int N, int k, int* c) {
  int x = 0;
  for (int i = 0; i < k; i++) {
    for (;;) {
      long b = binom(N - 1 - x, k - 1 - i);
      if (r < b) break;
      r -= b;
      x++;
    }
    c[i] = x++;
  }
}

static long rank_of(const int* c, int N, int k) {
  long r = 0;
  int x = 0;
  for (int i = 0; i < k; i++) {
    for (; x < c[i]; x++) r += binom(N - 1 - x, k - 1 - i);
    x = c[i] + 1;
  }
  return r;
}

tdcr_status tdcr_study_design_at(const tdcr_study* s, int i, tdcr_study_design* out) {
  memset(out, 0, sizeof *out);
  if (i < 0 || i >= s->n_design) return TDCR_EINVAL;
  if (i < s->n_placement) {
    out->n_lock = s->placement[i].n_lock;
    memcpy(out->lock, s->placement[i].lock, (size_t)out->n_lock * sizeof *out->lock);
    return TDCR_OK;
  }
  long r = i - s->n_placement;
  for (int j = 0; j < s->n_skip && s->skip[j] <= r; j++) r++;
  out->n_lock = s->every;
  unrank(r, s->robot->n_disk + 1, s->every, out->lock);
  return TDCR_OK;
}

tdcr_robot* tdcr_study_design_robot(const tdcr_study* s, int i) {
  tdcr_study_design d;
  if (tdcr_study_design_at(s, i, &d)) return NULL;
  return study_design_robot(s->robot, d.lock, d.n_lock);
}

int tdcr_study_design_find(const tdcr_study* s, const int* lock, int n) {
  for (int i = 0; i < s->n_placement; i++)
    if (s->placement[i].n_lock == n &&
        memcmp(s->placement[i].lock, lock, (size_t)n * sizeof *lock) == 0)
      return i;
  if (n != s->every || n == 0) return -1;
  long r = rank_of(lock, s->robot->n_disk + 1, n), below = 0;
  for (int j = 0; j < s->n_skip; j++) {
    if (s->skip[j] == r) return -1; /* a listed one: found above */
    if (s->skip[j] < r) below++;
  }
  return (int)(s->n_placement + r - below);
}

int tdcr_study_designs_run(const tdcr_study* s) {
  long per = (long)s->n_target * s->n_objective;
  long n = per > 0 ? (tdcr_study_size(s) + per - 1) / per : 0;
  return n < s->n_design ? (int)n : s->n_design;
}
