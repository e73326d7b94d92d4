/* runner.c: the full model as the search's state-transition function.
 *
 * A sequence is solved step by step with tdcr_solve_step; the state after
 * every solved prefix goes into a small cache of snapshots (tdcr_state,
 * LRU), and a later sequence starts from the snapshot of its longest cached
 * prefix. So the optimisers, which change the last step most often, and
 * the difference quotients, which perturb one step and keep its prefix,
 * never solve a prefix twice while it is cached. A prefix that failed is
 * cached too (with its status), so a failure is not retried. The end state
 * of every refined plan is pinned (never evicted), so a structure that
 * extends it by a step branches from that snapshot. Invariant: an
 * entry's snapshot is the equilibrium reached by solving exactly its steps
 * from the straight start, so replaying a plan from the start reproduces
 * what the search saw.
 *
 * The runner also owns the budget: every tdcr_solve_step is counted, and
 * once the goal's solve cap or time limit is reached (or the progress
 * callback asks to stop) no further solve is made.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "search_internal.h"

#define CACHE_SIZE 96

struct planner_cache_entry {
  int depth; /* steps solved, 1..TDCR_PLAN_MAX_STEPS; 0: empty */
  tdcr_step steps[TDCR_PLAN_MAX_STEPS];
  tdcr_state* state; /* after steps[depth-1] (when status is TDCR_OK) */
  tdcr_status status;
  uint64_t stamp;
  int pinned; /* never evicted: the end state of a refined plan, where children branch */
};

/* Same locks, gravity and loads: the steps differ at most in tensions. */
static int step_like(const tdcr_step* a, const tdcr_step* b) {
  if (a->n_lock != b->n_lock || a->n_load != b->n_load) return 0;
  if (memcmp(a->lock, b->lock, (size_t)a->n_lock * sizeof(int)) != 0) return 0;
  if (memcmp(a->gravity, b->gravity, sizeof a->gravity) != 0) return 0;
  for (int l = 0; l < a->n_load; l++) {
    const tdcr_load *x = &a->load[l], *y = &b->load[l];
    if (x->disk != y->disk || memcmp(x->force, y->force, sizeof x->force) != 0 ||
        memcmp(x->moment, y->moment, sizeof x->moment) != 0)
      return 0;
  }
  return 1;
}

static int step_equal(const tdcr_robot* r, const tdcr_step* a, const tdcr_step* b) {
  return memcmp(a->tension, b->tension, (size_t)r->n_tendon * sizeof(double)) == 0 &&
         step_like(a, b);
}

tdcr_status planner_runner_init(planner_runner* run, const tdcr_robot* r, const tdcr_goal* g,
                                const tdcr_plan_opts* o) {
  memset(run, 0, sizeof *run);
  run->r = r;
  run->g = g;
  run->max_solves = g->max_solves;
  run->t_start = tdcr_clock_s();
  run->t_limit = g->time_limit_s;
  run->progress = o->progress;
  run->user = o->user;
  run->n_res = planner_n_residual(g);
  run->n_unknown_max = 3 * r->n_disk + 3 * (r->n_lock > 1 ? r->n_lock - 1 : 0);
  int N = run->n_unknown_max, nr = run->n_res, big = N > nr ? N : nr;
  size_t n3 = (size_t)(3 * r->n_disk);
  if (!(run->d = tdcr_data_create(r)) || !(run->cw = tdcr_compliance_work_create(r)) ||
      !(run->start = tdcr_state_create(r)))
    goto fail;
  run->d->opts = o->solve;
  tdcr_state_save(run->d, run->start);
  run->entry = calloc(CACHE_SIZE, sizeof *run->entry);
  run->e = malloc((size_t)big * sizeof(double));
  run->e2 = malloc((size_t)big * sizeof(double));
  run->dedq = malloc((size_t)(nr > 0 ? nr : 1) * n3 * sizeof(double));
  run->J = malloc((size_t)N * (size_t)N * sizeof(double));
  run->dfdt = malloc((size_t)N * TDCR_MAX_TENDONS * sizeof(double));
  run->x = malloc((size_t)N * sizeof(double));
  run->f0 = malloc((size_t)big * sizeof(double));
  run->f1 = malloc((size_t)big * sizeof(double));
  run->piv = malloc((size_t)N * sizeof(int));
  if (!run->entry || !run->e || !run->e2 || !run->dedq || !run->J || !run->dfdt || !run->x ||
      !run->f0 || !run->f1 || !run->piv)
    goto fail;
  for (int i = 0; i < CACHE_SIZE; i++)
    if (!(run->entry[i].state = tdcr_state_create(r))) goto fail;
  run->n_entry = CACHE_SIZE;
  return TDCR_OK;
fail:
  run->n_entry = CACHE_SIZE;
  planner_runner_release(run);
  return TDCR_ENOMEM;
}

void planner_runner_release(planner_runner* run) {
  if (run->entry)
    for (int i = 0; i < run->n_entry; i++) tdcr_state_destroy(run->entry[i].state);
  free(run->entry);
  free(run->e);
  free(run->e2);
  free(run->dedq);
  free(run->J);
  free(run->dfdt);
  free(run->x);
  free(run->f0);
  free(run->f1);
  free(run->piv);
  tdcr_state_destroy(run->start);
  tdcr_compliance_work_destroy(run->cw);
  tdcr_data_destroy(run->d);
  memset(run, 0, sizeof *run);
}

int planner_budget_out(planner_runner* run) {
  if (run->stopped) return 1;
  if (run->n_solve >= run->max_solves) {
    run->stopped = 1;
    run->stopped_by = "max_solves";
  } else if (tdcr_clock_s() - run->t_start > run->t_limit) {
    run->stopped = 1;
    run->stopped_by = "time_limit";
  }
  return run->stopped;
}

/* the cached entry for exactly steps[0..depth-1], or NULL */
static planner_cache_entry* lookup(planner_runner* run, const tdcr_step* steps, int depth) {
  for (int i = 0; i < run->n_entry; i++) {
    planner_cache_entry* e = &run->entry[i];
    if (e->depth != depth) continue;
    int k = 0;
    while (k < depth && step_equal(run->r, &e->steps[k], &steps[k])) k++;
    if (k == depth) return e;
  }
  return NULL;
}

static double tension_dist2(const tdcr_robot* r, const tdcr_step* a, const tdcr_step* b) {
  double s = 0.0;
  for (int t = 0; t < r->n_tendon; t++)
    s += (a->tension[t] - b->tension[t]) * (a->tension[t] - b->tension[t]);
  return s;
}

/* Newton's start for step k of steps (solved from the equilibrium after
 * steps[0..k-1]): the cached equilibrium after k + 1 steps like these (the
 * same locks and scene, other tensions) whose tensions are nearest to
 * steps[0..k]'s, when they are nearer than the step is to its previous
 * one (the previous equilibrium, tdcr_solve_step's start); else NULL. In a
 * refinement it is the optimiser's previous point, or the point a
 * difference is taken from. */
static const tdcr_state* guess_for(planner_runner* run, const tdcr_step* steps, int k) {
  const tdcr_robot* r = run->r;
  double best = 0.0; /* the step's distance from its previous one (the straight start: 0 N) */
  if (k > 0)
    best = tension_dist2(r, &steps[k], &steps[k - 1]);
  else
    for (int t = 0; t < r->n_tendon; t++) best += steps[0].tension[t] * steps[0].tension[t];
  const tdcr_state* g = NULL;
  for (int i = 0; i < run->n_entry; i++) {
    const planner_cache_entry* e = &run->entry[i];
    if (e->depth != k + 1 || e->status != TDCR_OK) continue;
    double d2 = 0.0;
    int j = 0;
    for (; j <= k && step_like(&e->steps[j], &steps[j]); j++)
      d2 += tension_dist2(r, &e->steps[j], &steps[j]);
    if (j <= k || !(d2 < best)) continue;
    best = d2;
    g = e->state;
  }
  return g;
}

static void store(planner_runner* run, const tdcr_step* steps, int depth, tdcr_status st) {
  planner_cache_entry* e = NULL;
  for (int i = 0; i < run->n_entry; i++) {
    planner_cache_entry* c = &run->entry[i];
    if (c->depth == 0) {
      e = c;
      break;
    }
    if (!c->pinned && (!e || c->stamp < e->stamp)) e = c;
  }
  if (!e) e = &run->entry[0]; /* cannot happen: at most half the entries are pinned */
  e->depth = depth;
  memcpy(e->steps, steps, (size_t)depth * sizeof(tdcr_step));
  e->status = st;
  e->stamp = ++run->clock;
  if (st == TDCR_OK) tdcr_state_save(run->d, e->state);
}

tdcr_status planner_run(planner_runner* run, const tdcr_step* steps, int n) {
  const tdcr_robot* r = run->r;
  tdcr_data* d = run->d;
  int from = 0;
  for (int k = n; k >= 1; k--) {
    planner_cache_entry* e = lookup(run, steps, k);
    if (!e) continue;
    e->stamp = ++run->clock;
    if (e->status != TDCR_OK) return e->status;
    tdcr_state_restore(r, d, e->state);
    d->converged = 1;
    from = k;
    break;
  }
  if (from == 0) {
    tdcr_state_restore(r, d, run->start);
    d->converged = 1; /* straight and unloaded is an equilibrium */
  }
  for (int k = from; k < n; k++) {
    if (planner_budget_out(run)) return TDCR_ENOPLAN;
    tdcr_status st = tdcr_solve_step_from(r, d, &steps[k], guess_for(run, steps, k));
    run->n_solve++;
    store(run, steps, k + 1, st);
    if (st) return st;
  }
  return TDCR_OK;
}

const tdcr_state* planner_cached_state(planner_runner* run, const tdcr_step* steps, int depth) {
  planner_cache_entry* e = lookup(run, steps, depth);
  return e && e->status == TDCR_OK ? e->state : NULL;
}

void planner_pin(planner_runner* run, const tdcr_step* steps, int n) {
  int n_pinned = 0;
  for (int i = 0; i < run->n_entry; i++) n_pinned += run->entry[i].pinned;
  planner_cache_entry* e = lookup(run, steps, n);
  if (e && e->status == TDCR_OK && n_pinned < run->n_entry / 2) e->pinned = 1;
}

tdcr_status planner_cmi(planner_runner* run, tdcr_cmi* cmi) {
  double C[36];
  tdcr_status st = tdcr_compliance_cmi(run->r, run->d, run->cw, C, cmi);
  return st;
}

/* The base's smallest singular value (of the goal's measure) must exceed
 * its noise this many times, and the nearby point's ten times the base's
 * noise, for the floor to be skipped: the noise moves by much less than
 * that between points a finite-difference step apart. */
#define CMI_FAR 1e3
#define CMI_NEAR 10.0

tdcr_status planner_cmi_near(planner_runner* run, const tdcr_cmi* base, tdcr_cmi* cmi) {
  int c3 = run->g->measure == TDCR_MEASURE_CMI3;
  double noise = c3 ? base->noise3 : base->noise6;
  if (!base->has_floor || !((c3 ? base->sv3[2] : base->sv6[5]) > CMI_FAR * noise))
    return planner_cmi(run, cmi);
  double C[36], dC[36];
  tdcr_status st = tdcr_compliance(run->r, run->d, run->cw, C);
  if (st == TDCR_OK) st = tdcr_cmi_compute(C, cmi);
  if (st || (c3 ? cmi->sv3[2] : cmi->sv6[5]) > CMI_NEAR * noise) return st;
  st = tdcr_compliance_floor(run->r, run->d, run->cw, C, dC); /* close to it after all */
  if (st == TDCR_OK) tdcr_cmi_set_floor(cmi, dC);
  return st;
}

/* A value below the numerical floor counts as the floor: the search cannot
 * tell anything smaller apart, so it does not chase rounding noise. */
double planner_log_measure(const tdcr_goal* g, const tdcr_cmi* c) {
  int c3 = g->measure == TDCR_MEASURE_CMI3;
  double v = c3 ? c->cmi3_si : c->cmi6_si;
  if (c->has_floor) v = fmax(v, c3 ? c->cmi3_floor : c->cmi6_floor);
  return v > 0.0 ? log10(v) : -HUGE_VAL;
}
