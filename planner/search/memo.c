/* memo.c: the record of reach phases (refine.c's phase 1 and its
 * restarts), kept by the search's context (context.c) for one plan.
 *
 * The reach phase is deterministic in the structure, the start and whether
 * restarts are limited (planner_runner.reached_any). A stiffness objective
 * refines again, in its own pass, structures the baseline pass refined from
 * the same start; their reach phase is taken from this record instead of
 * being solved again. An entry made with restarts unlimited serves both
 * cases (its restarts are a superset); one made with them limited only
 * serves a limited one.
 */
#include <stdlib.h>
#include <string.h>

#include "search_internal.h"

#define NTAU (TDCR_PLAN_MAX_STEPS * TDCR_MAX_TENDONS)

typedef struct reach_entry {
  planner_structure st;
  double start[NTAU];
  int limited; /* reached_any when it was made */
  planner_reach result;
} reach_entry;

struct planner_reach_memo {
  int n, cap;
  reach_entry* e;
};

planner_reach_memo* planner_reach_memo_create(void) {
  return calloc(1, sizeof(planner_reach_memo));
}

void planner_reach_memo_destroy(planner_reach_memo* m) {
  if (!m) return;
  free(m->e);
  free(m);
}

static int same_locks(const planner_structure* a, const planner_structure* b) {
  if (a->n_step != b->n_step) return 0;
  for (int k = 0; k < a->n_step; k++) {
    if (a->n_lock[k] != b->n_lock[k]) return 0;
    for (int j = 0; j < a->n_lock[k]; j++)
      if (a->lock[k][j] != b->lock[k][j]) return 0;
  }
  return 1;
}

const planner_reach* planner_reach_find(const planner_reach_memo* m, const planner_structure* st,
                                        const double* start, int n_tau, int reached_any) {
  for (int i = 0; m && i < m->n; i++) {
    const reach_entry* e = &m->e[i];
    if ((!e->limited || reached_any) && same_locks(&e->st, st) &&
        memcmp(e->start, start, (size_t)n_tau * sizeof(double)) == 0)
      return &e->result;
  }
  return NULL;
}

void planner_reach_add(planner_reach_memo* m, const planner_structure* st, const double* start,
                       int n_tau, int limited, const planner_reach* result) {
  if (!m) return;
  if (m->n == m->cap) {
    int cap = m->cap ? 2 * m->cap : 32;
    reach_entry* e = realloc(m->e, (size_t)cap * sizeof *e);
    if (!e) return; /* out of memory only skips the record */
    m->e = e;
    m->cap = cap;
  }
  reach_entry* e = &m->e[m->n++];
  memset(e, 0, sizeof *e);
  e->st = *st;
  memcpy(e->start, start, (size_t)n_tau * sizeof(double));
  e->limited = limited;
  e->result = *result;
}
