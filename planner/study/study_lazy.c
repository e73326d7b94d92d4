/* study_lazy.c: a study's sampled targets, made when a plan needs them,
 * and its cost, counted from the file alone (its designs are computed
 * from their index in study_design.c).
 *
 * `designs: {every: 3}` on a 512-disk robot is C(513, 3) = 22,369,536
 * designs; made up front they took 0.8 GB and a minute before the first
 * plan. Here design i is computed from i: the listed placements first, then
 * the i-th k-subset of disks 0..n in lexicographic order (combinatorial
 * unranking), passing over the subsets that are listed placements (their
 * ranks are kept, ascending). Its robot is made per plan and destroyed
 * after it. A sampled target is a solve; target k is made the first time
 * a plan (or a CSV row) asks for it, from its own seed, so it is the same
 * whichever thread makes it first; a mutex guards the cache, not the
 * solve (two threads may both make target k; one copy is kept).
 */
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "study_internal.h"

struct tdcr_study_lazy {
  study_sample_spec sample;
  int n_sample;
  tdcr_study_target** made; /* (n_sample), NULL until made */
  pthread_mutex_t lock;
};

tdcr_status study_lazy_create(tdcr_study* s, const study_sample_spec* sp, int n_sample) {
  struct tdcr_study_lazy* z = calloc(1, sizeof *z);
  if (!z) return TDCR_ENOMEM;
  if (sp) z->sample = *sp;
  z->n_sample = n_sample;
  /* calloc: pages no target touched stay unallocated */
  if (n_sample > 0 && !(z->made = calloc((size_t)n_sample, sizeof *z->made))) {
    free(z);
    return TDCR_ENOMEM;
  }
  pthread_mutex_init(&z->lock, NULL);
  s->lazy = z;
  return TDCR_OK;
}

void study_lazy_destroy(struct tdcr_study_lazy* z) {
  if (!z) return;
  for (int i = 0; i < z->n_sample; i++)
    if (z->made[i]) {
      tdcr_goal_destroy(z->made[i]->goal);
      free(z->made[i]);
    }
  free(z->made);
  pthread_mutex_destroy(&z->lock);
  free(z);
}

/* ------------------------------------------------------------ targets */

const tdcr_study_target* tdcr_study_target_at(const tdcr_study* s, int i, char* err,
                                              size_t err_sz) {
  if (i < 0 || i >= s->n_target) {
    if (err && err_sz) snprintf(err, err_sz, "%s: no target %d", s->path ? s->path : "study", i);
    return NULL;
  }
  if (i < s->n_goal) return &s->target[i];
  struct tdcr_study_lazy* z = s->lazy;
  int k = i - s->n_goal;
  pthread_mutex_lock(&z->lock);
  tdcr_study_target* t = z->made[k];
  pthread_mutex_unlock(&z->lock);
  if (t) return t;
  tdcr_goal* g = NULL;
  char name[64];
  char why[512] = "";
  if (study_sample_target(s, &z->sample, k, &g, name, sizeof name, why, sizeof why)) {
    if (err && err_sz) snprintf(err, err_sz, "%s", why);
    return NULL;
  }
  t = calloc(1, sizeof *t);
  if (!t) {
    tdcr_goal_destroy(g);
    if (err && err_sz) snprintf(err, err_sz, "%s: out of memory", s->path ? s->path : "study");
    return NULL;
  }
  t->goal = g;
  snprintf(t->name, sizeof t->name, "%s", name);
  pthread_mutex_lock(&z->lock);
  if (z->made[k]) { /* another thread made the same target meanwhile */
    tdcr_goal_destroy(t->goal);
    free(t);
  } else {
    z->made[k] = t;
  }
  t = z->made[k];
  pthread_mutex_unlock(&z->lock);
  return t;
}

/* ------------------------------------------------------------ cost */

#define PLAN_CPU_S \
  0.23 /* per plan on paper-a (16 disks), both cores busy: docs/performance.md, Studies */
#define ROW_BYTES 400.0 /* a result held by the results file (tdcr_study_result) */

void tdcr_study_estimate(const tdcr_study* s, tdcr_study_cost* z) {
  memset(z, 0, sizeof *z);
  z->plans = (double)s->n_design * s->n_target * s->n_objective;
  z->run = (double)tdcr_study_size(s);
  double n = s->robot ? s->robot->n_disk : 16;
  int range = 0;
  for (int i = 0; i < s->n_objective; i++) range |= s->objective[i] == TDCR_STUDY_RANGE;
  /* a range row is two plans */
  z->seconds = z->run * PLAN_CPU_S * (n / 16.0) * (n / 16.0) * (range ? 2.0 : 1.0);
  double targets = fmin((double)s->n_target, z->run);
  z->bytes = z->run * ROW_BYTES + targets * (double)sizeof(tdcr_goal);
  z->line = s->size_line;
  z->col = s->size_col;
  z->key = s->size_key;
}
