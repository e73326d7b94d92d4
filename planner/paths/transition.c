/* transition.c: planning the tension path of one transition with OMPL, and
 * connecting every transition of a sequence.
 *
 * OMPL sees the box [0, tension_max] of applied tensions. Its validity
 * checker owns one tdcr_data (OMPL wants thread-safe checkers; the bridge
 * serialises the calls) and a cache of validated equilibria: a state is
 * solved warm from the nearest cached one (Euclidean in N), a motion from
 * the cached equilibrium of its first state, marched at the resolution, and
 * its end goes into the cache. Because friction makes an equilibrium depend
 * on the way it was reached, these checks only approximate the history of
 * the final path; so the path OMPL returns (simplified) is replayed from
 * the previous equilibrium in its order, and only a path that passes the
 * replay is returned. If the simplified path fails, the unsimplified one is
 * replayed; if that fails too, OMPL runs again with the next seed, within
 * the transition's time budget. The cache is a ring (the start state stays
 * in slot 0), so the checks, and with OMPL's seed the paths, are
 * deterministic. A displacement-driven step is planned as the tension-driven
 * step with the tensions it solves to (equivalent_step), which reaches the
 * same equilibrium (docs/displacement.md).
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ompl_bridge.h"
#include "paths_internal.h"
#include "tdcr_clock.h"

/* ---------------------------------------------------------------- checker */

typedef struct checker {
  paths_ctx* c;
  tdcr_data* d;     /* the checker's own data */
  int cap, n, next; /* cache capacity, entries, next slot to overwrite (1..cap-1) */
  double* q;        /* cached tensions (cap * n_t) */
  tdcr_state** st;  /* cached equilibria (cap) */
  tdcr_path_check chk;
} checker;

static void checker_release(checker* k) {
  for (int i = 0; k->st && i < k->cap; i++) tdcr_state_destroy(k->st[i]);
  free(k->st);
  free(k->q);
  tdcr_data_destroy(k->d);
  memset(k, 0, sizeof *k);
}

/* Allocate everything up front: the checks never allocate. */
static tdcr_status checker_init(checker* k, paths_ctx* c, const tdcr_data* from) {
  memset(k, 0, sizeof *k);
  k->c = c;
  k->cap = c->o.cache_size;
  k->d = tdcr_data_create(c->r);
  k->q = calloc((size_t)k->cap * c->n_t, sizeof(double));
  k->st = calloc((size_t)k->cap, sizeof *k->st);
  if (!k->d || !k->q || !k->st) goto fail;
  for (int i = 0; i < k->cap; i++)
    if (!(k->st[i] = tdcr_state_create(c->r))) goto fail;
  k->d->opts = from->opts;
  /* slot 0 doubles as the hand-over of the previous equilibrium */
  tdcr_state_save(from, k->st[0]);
  tdcr_state_restore(c->r, k->d, k->st[0]);
  paths_check_init(&k->chk);
  k->next = 1;
  return TDCR_OK;
fail:
  checker_release(k);
  return TDCR_ENOMEM;
}

static double dist2(const double* a, const double* b, int n) {
  double s = 0.0;
  for (int i = 0; i < n; i++) s += (a[i] - b[i]) * (a[i] - b[i]);
  return s;
}

static int nearest(const checker* k, const double* q, double* d2) {
  int best = 0;
  *d2 = HUGE_VAL;
  for (int i = 0; i < k->n; i++) {
    double e = dist2(q, k->q + (size_t)i * k->c->n_t, k->c->n_t);
    if (e < *d2) {
      *d2 = e;
      best = i;
    }
  }
  return best;
}

/* Remember the checker data's equilibrium at q (an exact match is
 * replaced: the later one was reached along a checked motion). */
static void remember(checker* k, const double* q) {
  double d2;
  int i = k->n ? nearest(k, q, &d2) : 0;
  if (!(k->n && d2 == 0.0)) {
    if (k->n < k->cap) {
      i = k->n++;
    } else {
      i = k->next;
      k->next = k->next + 1 < k->cap ? k->next + 1 : 1;
    }
  }
  memcpy(k->q + (size_t)i * k->c->n_t, q, k->c->n_t * sizeof(double));
  tdcr_state_save(k->d, k->st[i]);
}

/* Friction makes a state's validity depend on its history: a state that
 * fails when reached from cache slot i is tried again arriving from
 * q + res_tension s, for every sign pattern s (each tendon arriving falling
 * or rising), up to 4 tendons. Passing means some history makes it valid;
 * the motion checks and the replay judge the history the path really has. */
static int reach_by_approach(checker* k, int i, const double* t) {
  paths_ctx* c = k->c;
  if (c->n_t > 4) return 0;
  for (int mask = 0; mask < (1 << c->n_t); mask++) {
    tdcr_state_restore(c->r, k->d, k->st[i]);
    for (int j = 0; j < c->n_t; j++) {
      double x = t[j] + ((mask >> j) & 1 ? 1.0 : -1.0) * c->o.res_tension;
      c->step.tension[j] = x < 0 ? 0 : x > c->hi[j] ? c->hi[j] : x;
    }
    k->chk.n_solve++;
    if (tdcr_solve_step(c->r, k->d, &c->step) != TDCR_OK) continue;
    if (paths_solve_at(c, k->d, t, &k->chk) == TDCR_VALID) return 1;
  }
  return 0;
}

/* Bring the checker data to a valid equilibrium at q: the cached one, or a
 * solve warm from the nearest. Returns 1 if valid. */
static int reach(checker* k, const double* q) {
  double d2, t[TDCR_MAX_TENDONS] = {0};
  int i = nearest(k, q, &d2);
  tdcr_state_restore(k->c->r, k->d, k->st[i]);
  if (d2 == 0.0) return 1;
  memcpy(t, q, k->c->n_t * sizeof(double));
  tdcr_verdict v = paths_solve_at(k->c, k->d, t, &k->chk);
  if (v != TDCR_VALID && (v == TDCR_INVALID_NOCONV || !reach_by_approach(k, i, t))) return 0;
  remember(k, q);
  return 1;
}

static int cb_valid(const double* q, void* user) {
  return reach(user, q);
}

static int cb_motion(const double* a, const double* b, double* last_valid, void* user) {
  checker* k = user;
  double ta[TDCR_MAX_TENDONS] = {0}, tb[TDCR_MAX_TENDONS] = {0}, at = 0.0;
  if (last_valid) *last_valid = 0.0;
  if (!reach(k, a)) return 0;
  memcpy(ta, a, k->c->n_t * sizeof(double));
  memcpy(tb, b, k->c->n_t * sizeof(double));
  tdcr_verdict v = paths_march(k->c, k->d, ta, tb, &k->chk, &at);
  double end[TDCR_MAX_TENDONS];
  for (int i = 0; i < k->c->n_t; i++) end[i] = ta[i] + at * (tb[i] - ta[i]);
  if (v == TDCR_VALID || at > 0) remember(k, v == TDCR_VALID ? tb : end);
  if (v != TDCR_VALID && last_valid) *last_valid = at;
  return v == TDCR_VALID;
}

/* ---------------------------------------------------------------- results */

void tdcr_path_result_release(tdcr_path_result* res) {
  if (res) tdcr_path_release(&res->path);
}

/* a path of n states of dimension n_t from the bridge */
static tdcr_status make_path(tdcr_path* p, const double* x, int n, int n_t) {
  memset(p, 0, sizeof *p);
  p->tension = calloc((size_t)n * TDCR_MAX_TENDONS, sizeof(double));
  p->tip = calloc((size_t)n * 3, sizeof(double));
  if (!p->tension || !p->tip) {
    tdcr_path_release(p);
    return TDCR_ENOMEM;
  }
  for (int i = 0; i < n; i++)
    memcpy(p->tension + (size_t)i * TDCR_MAX_TENDONS, x + (size_t)i * n_t, n_t * sizeof(double));
  p->n_point = n;
  return TDCR_OK;
}

typedef struct log_relay {
  const tdcr_path_opts* o;
} log_relay;

static void relay_log(int level, const char* msg, void* user) {
  const log_relay* l = user;
  l->o->log(level, msg, l->o->log_user);
}

/* Replay a candidate path from d: TDCR_OK and 1 when it passes (res->path
 * takes it), 0 when not (res->check says why). */
static tdcr_status try_candidate(paths_ctx* c, tdcr_data* d, const double* x, int n,
                                 tdcr_path_result* res, int* ok) {
  tdcr_path p;
  tdcr_status st = make_path(&p, x, n, c->n_t);
  *ok = 0;
  if (st) return st;
  st = tdcr_path_replay(c->r, d, c->sc, c->to, &c->o, &p, &res->check);
  if (st == TDCR_OK && res->check.verdict == TDCR_VALID) {
    tdcr_path_release(&res->path);
    res->path = p;
    *ok = 1;
    return TDCR_OK;
  }
  tdcr_path_release(&p);
  return st;
}

/* ---------------------------------------------------------------- OMPL runs */

static void fill_problem(paths_ompl_problem* p, const paths_ctx* c, checker* k, log_relay* l,
                         const double* lo, double budget, long checks, int attempt) {
  paths_ompl_problem_default(p);
  p->dim = c->n_t;
  p->lo = lo;
  p->hi = c->hi;
  p->start = c->start;
  p->goal = c->goal;
  p->planner = c->o.planner;
  p->simplify_rounds = c->o.simplify_rounds;
  p->time_s = budget;
  p->max_checks = checks;
  p->seed = (c->o.seed - 1 + (unsigned long)attempt) % 4294967295UL + 1;
  p->optimize = c->o.optimize;
  p->goal_threshold = 1e-9 * (1.0 + c->hi[0]);
  p->valid = cb_valid;
  p->motion = cb_motion;
  p->user = k;
  if (c->o.log) {
    p->log = relay_log;
    p->log_user = l;
  }
}

/* OMPL runs until a path passes the replay or the budget is spent. */
static tdcr_status plan_ompl(paths_ctx* c, checker* k, tdcr_data* d, double t0,
                             tdcr_path_result* res) {
  double lo[TDCR_MAX_TENDONS] = {0};
  log_relay relay = {&c->o};
  char last[sizeof res->message] = "";
  long used = 0; /* validity checks of the runs so far, against o.max_checks */
  for (int attempt = 0; attempt < c->o.max_attempts; attempt++) {
    double budget = c->o.time_s - (tdcr_clock_s() - t0);
    if (budget < 0.02 * c->o.time_s) break;
    long checks = c->o.max_checks > 0 ? c->o.max_checks - used : 0;
    if (c->o.max_checks > 0 && checks < 1) break;
    paths_ompl_problem p;
    paths_ompl_result out;
    fill_problem(&p, c, k, &relay, lo, budget, checks, attempt);
    res->planned = 1;
    res->attempts++;
    tdcr_status st = paths_ompl_plan(&p, &out);
    used += out.n_checks;
    res->plan_time_s += out.plan_time_s + out.simplify_time_s;
    res->n_raw = out.n_raw;
    snprintf(last, sizeof last, "%s", out.message);
    int ok = 0;
    if (st == TDCR_OK) st = try_candidate(c, d, out.path, out.n_point, res, &ok);
    if (st == TDCR_OK && !ok && out.n_raw != out.n_point)
      st = try_candidate(c, d, out.raw, out.n_raw, res, &ok);
    if (st == TDCR_OK && !ok) {
      char why[256];
      snprintf(last, sizeof last, "%.200s, but its replay failed: %.250s", out.message,
               tdcr_path_check_str(&res->check, c->sc, why, sizeof why));
    }
    paths_ompl_result_release(&out);
    if (st == TDCR_OK && ok) {
      res->exact = 1;
      snprintf(res->message, sizeof res->message, "%.400s (%d waypoints, %d before simplification)",
               last, res->path.n_point, res->n_raw);
      return TDCR_OK;
    }
    if (st != TDCR_OK && st != TDCR_ENOPLAN) {
      snprintf(res->message, sizeof res->message, "%s", last);
      return st;
    }
    /* OMPL itself found nothing in the whole budget: another seed has none left */
    if (st == TDCR_ENOPLAN) break;
  }
  char budget[64];
  if (c->o.max_checks > 0) {
    snprintf(budget, sizeof budget, "%.3g s or %ld checks", c->o.time_s, c->o.max_checks);
  } else {
    snprintf(budget, sizeof budget, "%.3g s", c->o.time_s);
  }
  snprintf(res->message, sizeof res->message, "no valid path within %s (%d OMPL run%s; %.380s)",
           budget, res->attempts, res->attempts == 1 ? "" : "s", last[0] ? last : "no budget left");
  return TDCR_ENOPLAN;
}

/* ---------------------------------------------------------------- one transition */

/* The straight interpolation: TDCR_OK with *done = 1 when it is the path. */
static tdcr_status try_straight(paths_ctx* c, tdcr_data* d, tdcr_path_result* res, int* done) {
  double w[2 * TDCR_MAX_TENDONS];
  memcpy(w, c->start, c->n_t * sizeof(double));
  memcpy(w + c->n_t, c->goal, c->n_t * sizeof(double));
  tdcr_path p;
  tdcr_status st = make_path(&p, w, 2, c->n_t);
  *done = 0;
  if (st) return st;
  tdcr_state* before = tdcr_state_create(c->r);
  if (!before) {
    tdcr_path_release(&p);
    return TDCR_ENOMEM;
  }
  tdcr_state_save(d, before);
  st = tdcr_path_replay(c->r, d, c->sc, c->to, &c->o, &p, &res->straight_check);
  res->straight = st == TDCR_OK && res->straight_check.verdict == TDCR_VALID;
  if (res->straight && c->o.try_straight) {
    res->path = p;
    res->check = res->straight_check;
    snprintf(res->message, sizeof res->message, "straight interpolation");
    *done = 1;
  } else {
    if (res->straight) tdcr_state_restore(c->r, d, before);
    tdcr_path_release(&p);
  }
  tdcr_state_destroy(before);
  return st;
}

/* Start and goal must be valid before OMPL is asked (its INVALID_START and
 * INVALID_GOAL say nothing of why). */
static tdcr_status check_ends(paths_ctx* c, checker* k, tdcr_path_result* res) {
  char why[256];
  k->chk.segment = -1;
  if (paths_solve_at(c, k->d, c->start, &k->chk) != TDCR_VALID) {
    snprintf(res->message, sizeof res->message, "the start state is invalid: %s",
             tdcr_path_check_str(&k->chk, c->sc, why, sizeof why));
    return TDCR_ENOPLAN;
  }
  tdcr_state_save(k->d, k->st[0]);
  memcpy(k->q, c->start, c->n_t * sizeof(double));
  k->n = 1;
  if (!reach(k, c->goal)) {
    k->chk.segment = -2; /* no place on a path */
    snprintf(res->message, sizeof res->message, "the goal state is invalid: %s",
             tdcr_path_check_str(&k->chk, c->sc, why, sizeof why));
    return TDCR_ENOPLAN;
  }
  long n_solve = k->chk.n_solve;
  paths_check_init(&k->chk);
  k->chk.n_solve = n_solve;
  return TDCR_OK;
}

/* The tension-driven step equivalent to a displacement-driven one: solved
 * from d's equilibrium (d is left as it was), its applied tensions are the
 * solution's less the pretension. TDCR_EINVAL when a tendon ends below the
 * pretension (a slack tendon of a pretensioned robot), which no applied
 * tension reaches. */
static tdcr_status equivalent_step(const tdcr_robot* r, tdcr_data* d, const tdcr_step* to,
                                   tdcr_step* eq, char* msg, size_t msg_sz) {
  tdcr_state* before = tdcr_state_create(r);
  if (!before) return TDCR_ENOMEM;
  tdcr_state_save(d, before);
  tdcr_status st = tdcr_solve_step(r, d, to);
  if (st != TDCR_OK) snprintf(msg, msg_sz, "the displacement-driven step: %.400s", d->errmsg);
  *eq = *to;
  eq->input = TDCR_INPUT_TENSION;
  memset(eq->friction_dir, 0, sizeof eq->friction_dir);
  memset(eq->displacement, 0, sizeof eq->displacement);
  for (int k = 0; st == TDCR_OK && k < r->n_tendon; k++) {
    double t = d->tension[k] - r->pretension;
    /* below by more than the solve's tension tolerance (a moment r_d T at
       its residual tolerance) */
    if (t < -d->opts.tol_residual / r->pitch_tendon) {
      snprintf(msg, msg_sz,
               "tendon %d of the displacement-driven step carries %g N, below the pretension "
               "%g N: no tension path reaches it",
               k + 1, d->tension[k], r->pretension);
      st = TDCR_EINVAL;
    }
    eq->tension[k] = t > 0.0 ? t : 0.0;
  }
  tdcr_state_restore(r, d, before);
  tdcr_state_destroy(before);
  return st;
}

tdcr_status tdcr_path_plan(const tdcr_robot* r, tdcr_data* d, const tdcr_scene* sc,
                           const tdcr_step* to, const tdcr_path_opts* o, tdcr_path_result* res) {
  double t0 = tdcr_clock_s();
  paths_ctx c;
  checker k;
  int done = 0;
  memset(res, 0, sizeof *res);
  memset(&k, 0, sizeof k);
  paths_check_init(&res->straight_check);
  paths_check_init(&res->check);
  tdcr_step eq;
  if (to->input == TDCR_INPUT_DISPLACEMENT) {
    tdcr_status se = equivalent_step(r, d, to, &eq, res->message, sizeof res->message);
    if (se != TDCR_OK) {
      res->time_s = tdcr_clock_s() - t0;
      return se;
    }
    to = &eq;
  }
  tdcr_status st = paths_ctx_init(&c, r, d, sc, to, o, res->message, sizeof res->message);
  if (st == TDCR_OK && !paths_ompl_known(c.o.planner)) {
    snprintf(res->message, sizeof res->message, "unknown planner '%s' (known: %s)",
             c.o.planner ? c.o.planner : "", paths_ompl_names());
    st = TDCR_EINVAL;
  }
  if (st == TDCR_OK) st = try_straight(&c, d, res, &done);
  if (st == TDCR_OK && !done) st = checker_init(&k, &c, d);
  if (st == TDCR_OK && !done) st = check_ends(&c, &k, res);
  if (st == TDCR_OK && !done) st = plan_ompl(&c, &k, d, t0, res);
  res->n_check = k.chk.n_solve;
  checker_release(&k);
  paths_ctx_release(&c);
  if (st != TDCR_OK) tdcr_path_release(&res->path);
  res->time_s = tdcr_clock_s() - t0;
  return st;
}

const char* tdcr_path_planner_names(void) {
  return paths_ompl_names();
}

int tdcr_path_planner_known(const char* name) {
  return paths_ompl_known(name);
}

/* ---------------------------------------------------------------- sequences */

tdcr_status tdcr_paths_connect(const tdcr_robot* r, tdcr_data* d, const tdcr_scene* sc,
                               const tdcr_step* steps, int n_step, const tdcr_path_opts* o,
                               tdcr_path* paths, int* failed, char* err, size_t err_sz) {
  if (failed) *failed = -1;
  tdcr_data_reset(r, d);
  for (int i = 0; i < n_step; i++) {
    tdcr_path_result res;
    tdcr_status st = tdcr_path_plan(r, d, sc, &steps[i], o, &res);
    if (st != TDCR_OK) {
      if (failed) *failed = i;
      if (err && err_sz) snprintf(err, err_sz, "steps[%d]: %s", i, res.message);
      tdcr_path_result_release(&res);
      return st;
    }
    paths[i] = res.path; /* ownership moves to the caller */
  }
  return TDCR_OK;
}
