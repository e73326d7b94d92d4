/* plan.c: the planner's driver, tdcr_plan_run.
 *
 *  1. Structures: beam search over lock sequences, each scored by the
 *     decoupled surrogate (structure.c, surrogate.c): no model solve.
 *  2. Refinement, in the ranked order, up to goal->refine structures (and
 *     if none of them reaches the goal, up to as many more of the rest,
 *     closest surrogate fit first, until one does): NLopt
 *     on the full model (refine.c), reach the shape, then the CMI. A
 *     structure that extends a refined one by a step branches from it: its
 *     prefix tensions and the pinned snapshot of its end state.
 *  3. The reversed-order counterpart (tdcr_counterpart, paper VI-B) of every
 *     refined plan that has one within the goal's mechanisms (and portions:
 *     without a locked portion the two are the same sequence) is always
 *     evaluated: its reversed tensions
 *     are the start of its own refinement, which repairs the shape where
 *     gravity, friction or loads make the two differ, then optimises the
 *     CMI. The two are linked as a pair in the table, so a stiffness-aware
 *     request can switch between them. A structure already reached (as a
 *     search candidate or as a counterpart) is not refined a second time.
 *  4. Replay: every alternative is solved again from the straight start
 *     with the full model, and its reported shape errors and CMI are those
 *     of the replay, which is what `lockplan solve` will see.
 *  5. Ranking: reached plans (shape within tolerance and CMI within its
 *     bounds) first, ordered by the objective (closest shape for none);
 *     then the others, closest first. alt[0] is the plan. An alternative
 *     with the same steps as a better-ranked one (found again by a later
 *     pass) is merged into it: one row, every pass in found_for_set.
 * With objective none the search stops at the first reached plan (and its
 * counterpart). Everything is deterministic for a given goal: the only
 * random numbers come from the goal's seed, NLopt's algorithms used here
 * are deterministic (nlopt_srand is still seeded), and the budget counts
 * solves; only the wall-clock limit and the callback can cut a search short,
 * and the plan says so.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <nlopt.h>

#include "search_internal.h"

void tdcr_plan_opts_default(tdcr_plan_opts* o) {
  memset(o, 0, sizeof *o);
  tdcr_solve_opts_default(&o->solve);
}

void tdcr_plan_destroy(tdcr_plan* p) {
  if (!p) return;
  for (int i = 0; i < p->n_alt; i++)
    for (int k = 0; k < TDCR_PLAN_MAX_STEPS; k++) tdcr_path_release(&p->alt[i].path[k]);
  free(p->alt);
  free(p);
}

#define NTAU (TDCR_PLAN_MAX_STEPS * TDCR_MAX_TENDONS)

typedef struct alts {
  tdcr_plan_alt* a;
  planner_structure* st; /* structure of each alternative */
  double* reach;         /* its phase-1 tensions (NTAU each), where children branch */
  int* round;            /* the search round that found it (see tdcr_plan_run) */
  int n, cap;
  int cur;             /* the round that is running: earlier rounds' alternatives are not seen */
  tdcr_objective pass; /* the refinement pass that is running (alternatives of earlier ones do not
               keep a structure from being refined for this one's objective) */
} alts;

static int alts_push(alts* v) {
  if (v->n == v->cap) {
    int cap = v->cap ? 2 * v->cap : 16;
    tdcr_plan_alt* a = realloc(v->a, (size_t)cap * sizeof *a);
    if (!a) return -1;
    v->a = a;
    planner_structure* s = realloc(v->st, (size_t)cap * sizeof *s);
    if (!s) return -1;
    v->st = s;
    double* t = realloc(v->reach, (size_t)cap * NTAU * sizeof *t);
    if (!t) return -1;
    v->reach = t;
    int* rd = realloc(v->round, (size_t)cap * sizeof *rd);
    if (!rd) return -1;
    v->round = rd;
    v->cap = cap;
  }
  memset(&v->a[v->n], 0, sizeof v->a[v->n]);
  v->a[v->n].pair = -1;
  v->round[v->n] = v->cur;
  return v->n++;
}

/* an alternative of this pass with this structure that the search found
 * within tolerance */
static int reached_before(const alts* v, const planner_structure* st) {
  for (int i = 0; i < v->n; i++)
    if (v->round[i] == v->cur && v->a[i].found_for == v->pass && v->a[i].worst <= 1.0 &&
        planner_structure_same(&v->st[i], st))
      return 1;
  return 0;
}

static int add_alt(alts* v, const tdcr_robot* r, const tdcr_goal* g, const planner_structure* st,
                   const planner_refined* ref, tdcr_plan_origin origin) {
  int i = alts_push(v);
  if (i < 0) return -1;
  tdcr_plan_alt* a = &v->a[i];
  v->st[i] = *st;
  memcpy(v->reach + (size_t)i * NTAU, ref->tau_reach, NTAU * sizeof(double));
  a->n_step = st->n_step;
  planner_make_steps(r, g, st, ref->tau, a->step);
  a->origin = origin;
  a->found_for = v->pass;
  a->status = ref->status;
  a->worst = ref->status ? HUGE_VAL : ref->worst;        /* the search's values until the replay */
  a->measure = ref->status ? (double)NAN : ref->measure; /* log10 until the replay */
  a->cmi_ok = ref->status == TDCR_OK && ref->cmi_ok;
  memcpy(a->optimizer, ref->optimizer, sizeof a->optimizer);
  return i;
}

static int any_reached(const alts* v) {
  for (int i = 0; i < v->n; i++)
    if (v->round[i] == v->cur && v->a[i].found_for == v->pass && v->a[i].worst <= 1.0) return 1;
  return 0;
}

/* ------------------------------------------------------------ replay */

static void invalidate(tdcr_plan_alt* a) {
  double nan = (double)NAN;
  a->converged = a->shape_ok = a->cmi_ok = a->reached = a->model_ok = 0;
  a->violation_step = -1;
  memset(&a->validity, 0, sizeof a->validity);
  a->worst = HUGE_VAL;
  a->disk_error = nan;
  a->n_term = 0;
  a->cmi.cmi6_si = a->cmi.cmi6_mm = a->cmi.cmi3_si = a->cmi.cmi3_mm = nan;
  a->cmi.log10_cmi6_si = a->cmi.log10_cmi6_mm = a->cmi.log10_cmi3_si = a->cmi.log10_cmi3_mm = nan;
  a->measure = nan;
  for (int c = 0; c < 3; c++) a->tip[c] = nan;
  for (int k = 0; k < TDCR_PLAN_MAX_STEPS; k++)
    for (int t = 0; t < TDCR_MAX_TENDONS; t++) a->displacement[k][t] = nan;
}

/* The tension path into step k of a (transition.c), d moving along it
 * from the previous equilibrium; TDCR_ENOPLAN when none is valid. */
static tdcr_status path_into(planner_runner* run, tdcr_plan_alt* a, int k) {
  tdcr_path_opts o;
  tdcr_path_opts_default(&o);
  o.seed = run->g->seed;
  o.time_s = fmax(0.5, fmin(o.time_s, run->t_limit - (tdcr_clock_s() - run->t_start)));
  memcpy(o.tension_max, run->g->tension_max, sizeof o.tension_max);
  tdcr_path_result res;
  tdcr_status s = tdcr_path_plan(run->r, run->d, run->g->scene, &a->step[k], &o, &res);
  run->n_solve += res.straight_check.n_solve + res.n_check;
  tdcr_path_release(&a->path[k]);
  a->path[k] = res.path; /* empty unless s == TDCR_OK */
  return s;
}

/* Solve the alternative from the straight start (not from the cache) and
 * fill its shape errors and CMI. With a scene or a holding moment, each
 * step is reached through a valid tension path, or the alternative fails. */
static void replay(planner_runner* run, const planner_structure* st, tdcr_plan_alt* a) {
  const tdcr_robot* r = run->r;
  const tdcr_goal* g = run->g;
  tdcr_data* d = run->d;
  int paths = g->scene || r->holding_moment > 0;
  tdcr_validity violated;
  memset(&violated, 0, sizeof violated);
  invalidate(a);
  a->free_len = planner_free_length(r, st);
  a->whole_locked = planner_whole_locked(r, st);
  tdcr_data_reset(r, d);
  for (int k = 0; k < a->n_step; k++) {
    tdcr_status s;
    if (paths) {
      s = path_into(run, a, k);
    } else {
      s = tdcr_solve_step(r, d, &a->step[k]);
      run->n_solve++;
    }
    if (!s) s = tdcr_validity_check(r, d, &a->validity);
    if (s) {
      a->status = s;
      return;
    }
    memcpy(a->displacement[k], d->displacement, sizeof a->displacement[k]);
    /* the first step outside the model keeps its figures; its plan is never
     * reached and ranks after every valid one (rank_keys) */
    if (!a->validity.valid && a->violation_step < 0) {
      violated = a->validity;
      a->violation_step = k;
    }
  }
  a->model_ok = a->violation_step < 0;
  if (!a->model_ok) a->validity = violated;
  a->status = planner_cmi(run, &a->cmi);
  if (a->status) return;
  tdcr_plan_alt_score(r, g, d, a);
}

void tdcr_plan_alt_score(const tdcr_robot* r, const tdcr_goal* g, const tdcr_data* d,
                         tdcr_plan_alt* a) {
  a->converged = 1;
  a->n_term = tdcr_goal_errors(g, d, a->term, &a->worst);
  a->disk_error = 0.0;
  for (int t = 0; t < a->n_term; t++)
    if (a->term[t].kind == TDCR_TERM_DISK && a->term[t].error > a->disk_error)
      a->disk_error = a->term[t].error;
  a->shape_ok = a->worst <= 1.0;
  a->measure = g->measure == TDCR_MEASURE_CMI3 ? a->cmi.cmi3_si : a->cmi.cmi6_si;
  a->cmi_ok = a->measure >= g->cmi_min && a->measure <= g->cmi_max;
  a->reached = a->shape_ok && a->cmi_ok && a->model_ok;
  memcpy(a->tip, d->pos + 3 * r->n_disk, sizeof a->tip);
}

/* ------------------------------------------------------------ ranking */

typedef struct rank_item {
  double key[3];
  int index;
} rank_item;

static int by_key(const void* x, const void* y) {
  const rank_item *a = x, *b = y;
  for (int i = 0; i < 3; i++)
    if (a->key[i] != b->key[i]) return a->key[i] < b->key[i] ? -1 : 1;
  return a->index - b->index;
}

static void rank_keys(const tdcr_goal* g, const tdcr_plan_alt* a, double* key) {
  if (!a->converged) {
    key[0] = 3.0;
    key[1] = 0.0;
  } else if (!a->model_ok) { /* outside the model: after every valid shape */
    key[0] = 2.5;
    key[1] = a->violation_step;
  } else if (a->reached) {
    key[0] = 0.0;
    double lm = planner_log_measure(g, &a->cmi);
    if (!isfinite(lm)) lm = -1e300;
    /* range: the stiffest first (the most compliant is tdcr_plan.range_max) */
    key[1] = g->objective == TDCR_OBJECTIVE_MIN_CMI || g->objective == TDCR_OBJECTIVE_RANGE ? lm
             : g->objective == TDCR_OBJECTIVE_MAX_CMI                                       ? -lm
                                                      : a->worst;
  } else {
    key[0] = a->shape_ok ? 1.0 : 2.0;
    key[1] = a->worst;
  }
  key[2] = a->n_step;
}

/* Sort v by rank and remap the pair links. */
static tdcr_status rank(const tdcr_goal* g, alts* v) {
  int n = v->n;
  if (n == 0) return TDCR_OK; /* nothing evaluated (the search stopped early): v->a may be NULL */
  rank_item* it = malloc((size_t)(n > 0 ? n : 1) * sizeof *it);
  int* where = malloc((size_t)(n > 0 ? n : 1) * sizeof *where);
  tdcr_plan_alt* a = malloc((size_t)(n > 0 ? n : 1) * sizeof *a);
  planner_structure* s = malloc((size_t)(n > 0 ? n : 1) * sizeof *s);
  if (!it || !where || !a || !s) {
    free(it);
    free(where);
    free(a);
    free(s);
    return TDCR_ENOMEM;
  }
  for (int i = 0; i < n; i++) {
    it[i].index = i;
    rank_keys(g, &v->a[i], it[i].key);
  }
  qsort(it, (size_t)n, sizeof *it, by_key);
  for (int i = 0; i < n; i++) where[it[i].index] = i;
  for (int i = 0; i < n; i++) {
    a[i] = v->a[it[i].index];
    s[i] = v->st[it[i].index];
    if (a[i].pair >= 0) a[i].pair = where[a[i].pair];
  }
  if (n > 0) { /* v->a is NULL when the search stopped before any candidate */
    memcpy(v->a, a, (size_t)n * sizeof *a);
    memcpy(v->st, s, (size_t)n * sizeof *s);
  }
  free(it);
  free(where);
  free(a);
  free(s);
  return TDCR_OK;
}

/* 1 if a and b are the same sequence of steps, bit for bit (then their
 * replays are the same numbers too): locks, tensions, gravity and loads */
static int same_steps(const tdcr_robot* r, const tdcr_plan_alt* a, const tdcr_plan_alt* b) {
  if (a->n_step != b->n_step || a->origin != b->origin) return 0;
  for (int k = 0; k < a->n_step; k++) {
    const tdcr_step *s = &a->step[k], *t = &b->step[k];
    if (s->n_lock != t->n_lock || s->n_load != t->n_load ||
        memcmp(s->lock, t->lock, (size_t)s->n_lock * sizeof s->lock[0]) != 0 ||
        memcmp(s->tension, t->tension, (size_t)r->n_tendon * sizeof s->tension[0]) != 0 ||
        memcmp(s->gravity, t->gravity, sizeof s->gravity) != 0)
      return 0;
    for (int l = 0; l < s->n_load; l++) {
      const tdcr_load *p = &s->load[l], *q = &t->load[l];
      if (p->disk != q->disk || memcmp(p->force, q->force, sizeof p->force) != 0 ||
          memcmp(p->moment, q->moment, sizeof p->moment) != 0)
        return 0;
    }
  }
  return 1;
}

/* After the ranking: an alternative whose steps equal a better-ranked one's
 * (two passes, e.g. the baseline and min_cmi, refining a structure from
 * the same start to the same tensions) is dropped, and the one kept lists
 * every pass that found it (found_for_set; found_for the first of them).
 * Pairs are renumbered; a pair that pointed at a dropped one points at the
 * one kept. The kept one's optimizer text is its own pass's. */
static void merge_identical(const tdcr_robot* r, alts* v) {
  int n = v->n, m = 0;
  if (n <= 0) return; /* (<= : GCC's -Walloc-size-larger-than otherwise sees a negative n) */
  int* to = malloc((size_t)n * sizeof *to); /* old index -> new index */
  if (!to) return;                          /* no memory: the table keeps its duplicates */
  for (int i = 0; i < n; i++) v->a[i].found_for_set = 1u << v->a[i].found_for;
  for (int i = 0; i < n; i++) {
    int dup = -1;
    for (int j = 0; j < m && dup < 0; j++)
      if (same_steps(r, &v->a[j], &v->a[i])) dup = j;
    if (dup >= 0) {
      tdcr_plan_alt* k = &v->a[dup];
      k->found_for_set |= v->a[i].found_for_set;
      if (v->a[i].found_for < k->found_for) k->found_for = v->a[i].found_for;
      for (int s = 0; s < TDCR_PLAN_MAX_STEPS; s++) tdcr_path_release(&v->a[i].path[s]);
      to[i] = dup;
      continue;
    }
    if (m != i) {
      v->a[m] = v->a[i];
      v->st[m] = v->st[i];
    }
    to[i] = m++;
  }
  for (int i = 0; i < m; i++)
    if (v->a[i].pair >= 0) v->a[i].pair = to[v->a[i].pair];
  v->n = m;
  free(to);
}

/* ------------------------------------------------------------ driver */

static int progress(planner_runner* run, const char* phase, int done, int total, const alts* v) {
  if (!run->progress) return run->stopped;
  tdcr_plan_progress p = {phase,    done, total, run->n_solve, tdcr_clock_s() - run->t_start,
                          HUGE_VAL, 0};
  for (int i = 0; i < v->n; i++) {
    if (v->a[i].worst < p.best_worst) p.best_worst = v->a[i].worst;
    if (v->a[i].worst <= 1.0) p.best_reached = 1;
  }
  if (run->progress(run->user, &p) && !run->stopped) {
    run->stopped = 1;
    run->stopped_by = "callback";
  }
  return run->stopped;
}

/* 1 if every lock of st is one of the goal's mechanisms, and it locks the
 * whole backbone only where the goal allows it */
static int allowed(const tdcr_robot* r, const tdcr_goal* g, const planner_structure* st) {
  if (!g->full_lock && planner_whole_locked(r, st)) return 0;
  for (int k = 0; k < st->n_step; k++)
    for (int j = 0; j < st->n_lock[k]; j++) {
      int ok = 0;
      for (int m = 0; m < g->n_mechanism; m++) ok |= g->mechanism[m] == st->lock[k][j];
      if (!ok) return 0;
    }
  return 1;
}

/* Start of candidate c: when a refined alternative has c's structure
 * without its last step, c branches from it (its phase-1 tensions, whose end
 * state is pinned in the cache, so that prefix is not solved again), with
 * the surrogate's tensions for the new step; else the surrogate's. */
static void branch_start(const alts* v, const planner_candidate* c, int nt, double* tau) {
  memcpy(tau, c->tau, NTAU * sizeof(double));
  if (c->st.n_step < 2) return;
  planner_structure parent = c->st;
  parent.n_step--;
  for (int i = 0; i < v->n; i++)
    if (v->round[i] == v->cur && v->a[i].status == TDCR_OK &&
        planner_structure_same(&v->st[i], &parent)) {
      memcpy(tau, v->reach + (size_t)i * NTAU, (size_t)(parent.n_step * nt) * sizeof(double));
      return;
    }
}

/* Refine candidate c (from its parent's tensions when branch is set, see
 * branch_start, else from c's own), then its counterpart. Returns 0, or -1
 * on no memory. */
static int refine_one(planner_search* s, const planner_candidate* c, alts* v, int branch) {
  planner_runner* run = &s->run;
  const tdcr_robot* r = run->r;
  const tdcr_goal* g = run->g;
  planner_refined ref;
  double start[NTAU];
  if (branch)
    branch_start(v, c, r->n_tendon, start);
  else
    memcpy(start, c->tau, sizeof start);
  run->reached_any = any_reached(v);
  planner_refine(s, &c->st, start, &ref);
  int i = add_alt(v, r, g, &c->st, &ref, TDCR_ORIGIN_SEARCH);
  if (i < 0) return -1;
  if (ref.status) return 0;
  tdcr_step cp[TDCR_PLAN_MAX_STEPS];
  tdcr_counterpart_info info;
  if (tdcr_counterpart(r, v->a[i].step, v->a[i].n_step, cp, &info) != TDCR_OK || !info.found)
    return 0;
  planner_structure cst;
  planner_structure_of(cp, c->st.n_step, &cst);
  if (planner_structure_same(&cst, &c->st)) return 0; /* no portion: the same sequence */
  if (!allowed(r, g, &cst)) return 0; /* a mechanism (or full lock) the goal does not allow */
  double tau[TDCR_PLAN_MAX_STEPS * TDCR_MAX_TENDONS];
  for (int k = 0; k < cst.n_step; k++)
    memcpy(tau + k * r->n_tendon, cp[k].tension, (size_t)r->n_tendon * sizeof(double));
  planner_refined cref;
  if (reached_before(v, &cst)) {
    /* evaluated as reversed, not refined again: its structure is covered */
    memset(&cref, 0, sizeof cref);
    memcpy(cref.tau, tau, sizeof cref.tau);
    planner_make_steps(r, g, &cst, tau, cp);
    cref.status = planner_run(run, cp, cst.n_step);
    cref.worst = cref.status ? HUGE_VAL : planner_eval_residual(run);
  } else {
    run->reached_any = any_reached(v);
    planner_refine(s, &cst, tau, &cref);
  }
  int j = add_alt(v, r, g, &cst, &cref, TDCR_ORIGIN_COUNTERPART);
  if (j < 0) return -1;
  v->a[i].pair = j;
  v->a[j].pair = i;
  return 0;
}

/* One refinement pass for the objective of gp (a copy of the goal; run->g
 * points to it meanwhile): the candidates ranked for it, refined in that
 * order (every one for the oracle), then, when none reached the goal, the
 * rest by surrogate error. */
static tdcr_status refine_pass(planner_search* s, const tdcr_goal* gp, const planner_candidate* all,
                               int n_cand, alts* v, tdcr_plan* plan) {
  planner_runner* run = &s->run;
  const tdcr_goal* g0 = run->g;
  planner_candidate* cand = malloc((size_t)(n_cand > 0 ? n_cand : 1) * sizeof *cand);
  int* rest = malloc((size_t)(n_cand > 0 ? n_cand : 1) * sizeof *rest);
  tdcr_status st = TDCR_ENOMEM;
  if (!cand || !rest) goto done;
  memcpy(cand, all, (size_t)n_cand * sizeof *cand);
  if ((st = planner_rank_candidates(gp, cand, n_cand))) goto done;
  run->g = gp;
  v->pass = gp->objective;
  int n_ref = gp->exhaustive || n_cand < gp->refine ? n_cand : gp->refine, n_rest = 0;
  st = TDCR_ENOMEM;
  for (int i = 0; i < n_ref; i++) {
    if (progress(run, "refine", i, n_ref, v) || planner_budget_out(run)) break;
    if (!allowed(run->r, gp, &cand[i].st)) continue;
    if (reached_before(v, &cand[i].st)) continue; /* already reached as a counterpart */
    if (refine_one(s, &cand[i], v, 1) != 0) goto done;
    plan->n_refined++;
    if (gp->objective == TDCR_OBJECTIVE_NONE && gp->cmi_min <= 0.0 && !isfinite(gp->cmi_max) &&
        any_reached(v))
      break;
  }
  /* max_cmi: the one-step structures too (nothing locked: the most
   * compliant the robot can be), whatever the surrogate's error; one step
   * is cheap to refine, and the surrogate, fitted on locked portions,
   * misjudges the free robot under gravity (with 5 mechanisms it ranked
   * the free {0} beyond the refined ones where the oracle reaches it) */
  for (int i = n_ref; i < n_cand && gp->objective == TDCR_OBJECTIVE_MAX_CMI; i++) {
    if (cand[i].st.n_step != 1 || !allowed(run->r, gp, &cand[i].st)) continue;
    if (planner_budget_out(run) || reached_before(v, &cand[i].st)) continue;
    if (refine_one(s, &cand[i], v, 1) != 0) goto done;
    plan->n_refined++;
  }
  /* none reached (a stiffness ranking can put only structures that fail on
   * the full model first): the rest by surrogate error, until one reaches */
  for (int i = n_ref; i < n_cand; i++) rest[n_rest++] = i;
  for (int i = 1; i < n_rest; i++) /* stable insertion sort by score */
    for (int j = i; j > 0 && cand[rest[j]].score < cand[rest[j - 1]].score; j--) {
      int t = rest[j];
      rest[j] = rest[j - 1];
      rest[j - 1] = t;
    }
  for (int i = 0; i < n_rest && i < gp->refine && !any_reached(v); i++) {
    const planner_candidate* c = &cand[rest[i]];
    if (progress(run, "refine", n_ref + i, n_ref + n_rest, v) || planner_budget_out(run)) break;
    if (!allowed(run->r, gp, &c->st)) continue;
    if (refine_one(s, c, v, 1) != 0) goto done;
    plan->n_refined++;
  }
  st = TDCR_OK;
done:
  run->g = g0;
  free(rest);
  free(cand);
  return st;
}

/* Polishing (default search, stiffness objectives): the search's best
 * POLISH_STRUCTURES distinct structures of the pass are refined again from
 * their own tensions and POLISH_STARTS more starts (the oracle's
 * multistart, refine.c), because the CMI is strongly multimodal in the
 * tensions: the same structure reaches the shape with CMIs that differ by
 * tens of per cent, or by orders of magnitude where a direction stiffens.
 * Then up to POLISH_MISSES near misses: structures of two or more steps
 * that ended within POLISH_NEAR tolerances of the shape with a measure
 * better than the best reached one. The reach phase is local, and from
 * another start such a structure often reaches the shape (on the gap
 * benchmark, paper-b's most compliant {0} -> {0,4} ends 8 tolerances off
 * from the surrogate's start and reaches from a random one). A one-step
 * structure has no earlier tensions to vary and no locked portion, and its
 * miss is the shape's distance from what three tensions make: it is left
 * out. */
#define POLISH_STRUCTURES 3
#define POLISH_STARTS 3
#define POLISH_MISSES 2
#define POLISH_NEAR 10.0

static int in_list(const planner_structure* l, int n, const planner_structure* st) {
  for (int i = 0; i < n; i++)
    if (planner_structure_same(&l[i], st)) return 1;
  return 0;
}

/* Refine alternative best's structure again from its tensions and
 * POLISH_STARTS random starts, under goal gp with the oracle's multistart.
 * Returns 0, or 1 when out of memory. */
static int refine_again(planner_search* s, const tdcr_goal* gp, alts* v, int best,
                        tdcr_plan* plan) {
  planner_runner* run = &s->run;
  const tdcr_goal* g0 = run->g;
  int nt = run->r->n_tendon;
  tdcr_goal gx = *gp; /* shallow, as in search */
  gx.exhaustive = 1;
  gx.multistart = POLISH_STARTS + 1;
  planner_candidate c;
  memset(&c, 0, sizeof c);
  c.st = v->st[best];
  for (int k = 0; k < c.st.n_step; k++)
    memcpy(c.tau + k * nt, v->a[best].step[k].tension, (size_t)nt * sizeof(double));
  run->g = &gx;
  int fail = refine_one(s, &c, v, 0);
  run->g = g0;
  if (!fail) plan->n_refined++;
  return fail;
}

/* The pass's alternative with the best measure, reached (near = 0) or a
 * near miss (near = 1: within POLISH_NEAR tolerances, better than bar),
 * whose structure is not in done[0..n_done-1]; -1 if none. */
static int polish_pick(const alts* v, double sign, int near, double bar,
                       const planner_structure* done, int n_done) {
  int best = -1;
  for (int i = 0; i < v->n; i++) {
    const tdcr_plan_alt* a = &v->a[i];
    int ok = near ? a->worst > 1.0 && a->worst <= POLISH_NEAR && sign * a->measure < sign * bar &&
                        v->st[i].n_step > 1
                  : a->worst <= 1.0 && a->cmi_ok;
    if (v->round[i] != v->cur || a->found_for != v->pass || !ok || !isfinite(a->measure) ||
        in_list(done, n_done, &v->st[i]))
      continue;
    if (best < 0 || sign * a->measure < sign * v->a[best].measure) best = i;
  }
  return best;
}

static tdcr_status polish(planner_search* s, const tdcr_goal* gp, alts* v, tdcr_plan* plan) {
  planner_runner* run = &s->run;
  double sign = gp->objective == TDCR_OBJECTIVE_MAX_CMI ? -1.0 : 1.0;
  planner_structure done[POLISH_STRUCTURES + POLISH_MISSES];
  int n_done = 0;
  for (int n = 0; n < POLISH_STRUCTURES && !planner_budget_out(run); n++) {
    int best = polish_pick(v, sign, 0, 0.0, done, n_done);
    if (best < 0) break;
    done[n_done++] = v->st[best];
    if (refine_again(s, gp, v, best, plan)) return TDCR_ENOMEM;
  }
  /* near misses that would beat the best reached measure: the reach phase
   * is local, and another start may reach the shape with that structure */
  for (int n = 0; n < POLISH_MISSES && !planner_budget_out(run); n++) {
    int top = polish_pick(v, sign, 0, 0.0, NULL, 0);
    double bar = top < 0 ? sign * HUGE_VAL : v->a[top].measure;
    int best = polish_pick(v, sign, 1, bar, done, n_done);
    if (best < 0) break;
    done[n_done++] = v->st[best];
    if (refine_again(s, gp, v, best, plan)) return TDCR_ENOMEM;
  }
  return TDCR_OK;
}

/* Rescue (default search, nothing reached): the RESCUE_STRUCTURES
 * distinct structures that came closest are refined again from their own
 * tensions and POLISH_STARTS random starts (the oracle's multistart). The
 * reach phase is local, and with friction the residual jumps where a
 * tension crosses its previous step's value (the capstan's direction
 * flips), so a start on the wrong side can stall far from a target that
 * the same structure reaches (a paper-b target 8.3 mm off without it). */
#define RESCUE_STRUCTURES 2

static tdcr_status rescue(planner_search* s, alts* v, tdcr_plan* plan) {
  planner_runner* run = &s->run;
  const tdcr_goal* gp = run->g;
  planner_structure done[RESCUE_STRUCTURES];
  for (int n_done = 0; n_done < RESCUE_STRUCTURES && !any_reached(v) && !planner_budget_out(run);
       n_done++) {
    int best = -1;
    for (int i = 0; i < v->n; i++) {
      if (v->round[i] != v->cur || !isfinite(v->a[i].worst) || in_list(done, n_done, &v->st[i]))
        continue;
      if (best < 0 || v->a[i].worst < v->a[best].worst) best = i;
    }
    if (best < 0) break;
    done[n_done] = v->st[best];
    if (refine_again(s, gp, v, best, plan)) return TDCR_ENOMEM;
  }
  return TDCR_OK;
}

/* The passes: a stiffness objective first runs the baseline pass
 * (objective none: exactly the plan that objective would return), so that
 * the ranking, which sees both, can never pick a plan worse than it; range
 * runs min_cmi and max_cmi after it. The oracle runs its objectives alone. */
static tdcr_status search(planner_search* s, planner_surrogate* sur, tdcr_rng* rng, alts* v,
                          tdcr_plan* plan) {
  planner_runner* run = &s->run;
  const tdcr_goal* g = run->g;
  planner_candidate* cand = NULL;
  int n_cand = 0;
  tdcr_status st = planner_search_structures(run->r, g, sur, rng, run, &cand, &n_cand);
  if (st) return st;
  plan->n_structure = n_cand;
  tdcr_objective pass[3];
  int n_pass = 0;
  if (g->objective == TDCR_OBJECTIVE_NONE || !g->exhaustive) pass[n_pass++] = TDCR_OBJECTIVE_NONE;
  if (g->objective == TDCR_OBJECTIVE_MIN_CMI || g->objective == TDCR_OBJECTIVE_RANGE)
    pass[n_pass++] = TDCR_OBJECTIVE_MIN_CMI;
  if (g->objective == TDCR_OBJECTIVE_MAX_CMI || g->objective == TDCR_OBJECTIVE_RANGE)
    pass[n_pass++] = TDCR_OBJECTIVE_MAX_CMI;
  for (int p = 0; p < n_pass && st == TDCR_OK; p++) {
    tdcr_goal gp = *g; /* shallow: shares g's strings and scene, never destroyed */
    gp.objective = pass[p];
    st = refine_pass(s, &gp, cand, n_cand, v, plan);
    if (st == TDCR_OK && pass[p] != TDCR_OBJECTIVE_NONE && !g->exhaustive)
      st = polish(s, &gp, v, plan);
  }
  if (st == TDCR_OK && !g->exhaustive && !any_reached(v)) st = rescue(s, v, plan);
  free(cand);
  return st;
}

/* The oracle (search: {exhaustive: true}) first runs the default search
 * with the same seed, as round 0 of the same table, and then its own, as
 * round 1. Each round sees only its own alternatives (reached structures,
 * branch starts, polishing), so round 1 is the exhaustive search as it
 * would run alone, and the ranking, which sees both, can never pick a plan
 * worse than the default's: the oracle reaches wherever the default does
 * (issue 24: with 5 mechanisms, min_cmi and gravity, the exhaustive search
 * alone once missed a target that the default reached, because its
 * multistart did not include the default's branch and polish starts). */
static tdcr_status oracle_default_round(planner_search* s, planner_surrogate* sur,
                                        const tdcr_goal* g, alts* v, tdcr_plan* plan) {
  if (!g->exhaustive) return TDCR_OK;
  planner_runner* run = &s->run;
  tdcr_goal gd = *g; /* shallow, as in search */
  gd.exhaustive = 0;
  tdcr_rng rng;
  tdcr_rng_seed(&rng, g->seed);
  run->g = &gd;
  v->cur = 0;
  tdcr_status st = search(s, sur, &rng, v, plan);
  run->g = g;
  v->cur = 1;
  return st;
}

/* The stiffest and the most compliant reached alternatives (by the
 * measure, a value below its floor counting as the floor). */
static void find_range(const tdcr_goal* g, tdcr_plan* p) {
  double lo = HUGE_VAL, hi = -HUGE_VAL;
  p->range_min = p->range_max = -1;
  p->range_ratio = (double)NAN;
  p->range_ratio_bound = 0;
  for (int i = 0; i < p->n_alt; i++) {
    if (!p->alt[i].reached) continue;
    double lm = planner_log_measure(g, &p->alt[i].cmi);
    if (!isfinite(lm)) continue;
    if (lm < lo) {
      lo = lm;
      p->range_min = i;
    }
    if (lm > hi) {
      hi = lm;
      p->range_max = i;
    }
  }
  if (p->range_min < 0) return;
  const tdcr_cmi* c = &p->alt[p->range_min].cmi;
  p->range_ratio = pow(10.0, hi - lo);
  p->range_ratio_bound = g->measure == TDCR_MEASURE_CMI3 ? c->below_floor3 : c->below_floor6;
}

tdcr_status tdcr_plan_run(const tdcr_robot* r, const tdcr_goal* g, const tdcr_plan_opts* o,
                          tdcr_plan** out, char* err, size_t err_sz) {
  tdcr_plan_opts def;
  if (!o) {
    tdcr_plan_opts_default(&def);
    o = &def;
  }
  *out = NULL;
  if (o->stopped_by) *o->stopped_by = NULL;
  if (g->n_mechanism < 1 || g->n_tension_max == 0)
    return tdcr_errf(TDCR_EINVAL, err, err_sz,
                     "plan: the goal was not checked against the robot "
                     "(tdcr_goal_check)");
  planner_search ctx;
  planner_runner* run = &ctx.run;
  planner_surrogate* sur = NULL;
  alts v = {NULL, NULL, NULL, NULL, 0, 0, 0, TDCR_OBJECTIVE_NONE};
  tdcr_plan* plan = calloc(1, sizeof *plan);
  tdcr_status st = TDCR_ENOMEM;
  if (!plan) return st;
  if ((st = planner_search_init(&ctx, r, g, o))) goto fail;
  st = TDCR_ENOMEM;
  if (!(sur = planner_surrogate_create(r, g))) goto fail_run;
  nlopt_srand(g->seed);
  if ((st = oracle_default_round(&ctx, sur, g, &v, plan))) goto fail_run;
  tdcr_rng rng;
  tdcr_rng_seed(&rng, g->seed);
  if ((st = search(&ctx, sur, &rng, &v, plan))) goto fail_run;
  for (int i = 0; i < v.n; i++) {
    progress(run, "verify", i, v.n, &v);
    replay(run, &v.st[i], &v.a[i]);
  }
  if ((st = rank(g, &v))) goto fail_run;
  merge_identical(r, &v);
  if (v.n == 0 || !v.a[0].converged) {
    st = TDCR_ENOPLAN;
    if (v.n == 0 && run->stopped)
      tdcr_errf(TDCR_EINVAL, err, err_sz,
                "plan: the search stopped (%s) before a candidate was evaluated", run->stopped_by);
    else
      tdcr_errf(TDCR_EINVAL, err, err_sz,
                "plan: no candidate sequence converged (%d tried, %ld solves%s%s)", v.n,
                run->n_solve, run->stopped ? ", stopped by " : "",
                run->stopped ? run->stopped_by : "");
    goto fail_run;
  }
  plan->alt = v.a;
  plan->n_alt = v.n;
  plan->reached = v.a[0].reached;
  plan->n_solve = run->n_solve;
  plan->stopped = run->stopped;
  plan->stopped_by = run->stopped_by;
  plan->time_s = tdcr_clock_s() - run->t_start;
  if (o->stopped_by) *o->stopped_by = run->stopped_by;
  find_range(g, plan);
  free(v.st);
  free(v.reach);
  free(v.round);
  planner_surrogate_destroy(sur);
  planner_search_release(&ctx);
  *out = plan;
  return TDCR_OK;
fail_run:
  if (o->stopped_by) *o->stopped_by = run->stopped_by;
  planner_surrogate_destroy(sur);
  planner_search_release(&ctx);
fail:
  free(v.a);
  free(v.st);
  free(v.reach);
  free(v.round);
  free(plan);
  return st;
}
