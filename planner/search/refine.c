/* refine.c: the continuous part of the search on the full model (gravity,
 * friction and the goal's loads on), with NLopt.
 *
 * Phase 1, reach the shape: minimise f = 1/2 |e|^2 + 1/2 w |tau/tau_max|^2
 * (e the scaled residual of shape.c, w small: the common mode of the
 * tensions barely moves the shape) over the tensions of every step, inside
 * their bounds, with NLopt's SLSQP. Gradient: for the last step alone from
 * the model's sensitivity (planner_sensitivity: one linearisation, no
 * solve); with earlier steps' tensions too, by the chain rule through the
 * steps (planner_chain_sensitivity: one linearisation per step, no solve).
 * Only if a prefix's snapshot has left the runner's cache, an earlier step
 * i falls back to forward differences of re-solves of steps i..k, taken
 * from the last step backwards so that every perturbed run finds its
 * prefix in the cache. The
 * phase stops once every term is well inside its tolerance; when it ends
 * outside the tolerance it is restarted from scaled tensions (restarts).
 *
 * Phase 2, the stiffness objective: minimise or maximise log10 of the
 * goal's CMI measure over the last step's tensions (one solve from the
 * cached prefix per point; the earlier steps fix the locked portions, and
 * the last step's common mode is the freedom left), subject to every term
 * staying within MARGIN of its tolerance and to the CMI bounds, with
 * SLSQP's inequality constraints. Constraint gradients come from the
 * sensitivity, the objective's from differences of re-solves. SLSQP may
 * step outside the feasible set, so the best feasible point seen is kept.
 *
 * NLopt return codes: creation and every setter are checked (adding a
 * constraint to an algorithm that does not support them fails with
 * NLOPT_INVALID_ARGS, and the phase is then not run rather than run without
 * them); whatever nlopt_optimize returns, the best point seen is used (for
 * phase 2 the best feasible one), and the result of each phase goes into
 * the plan's table (planner_refined.optimizer), so a failure shows. A
 * model solve that fails inside an objective stores its status and calls
 * nlopt_force_stop (STYLE 5), so the reported status is the model's.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <nlopt.h>

#include "search_internal.h"

#define REG 1e-4            /* tension penalty weight (as in the surrogate) */
#define STOP_WORST 0.25     /* phase 1 stops when every term is within 25 % of its tolerance */
#define MARGIN 0.9          /* phase 2 keeps every term within 90 % of its tolerance */
#define RESTART_WORST 5     /* phase 1 is restarted when it ends between 1 and 5 tolerances, */
#define RESTART_REACHED 1.5 /* or 1.5 once another plan reached the goal */
#define NTAU (TDCR_PLAN_MAX_STEPS * TDCR_MAX_TENDONS)

typedef struct refine_ctx {
  planner_search* s;        /* the search context (context.c) */
  planner_runner* run;      /* &s->run */
  planner_reach_memo* memo; /* s->memo */
  const planner_structure* st;
  nlopt_opt opt;
  int nt, n_tau;
  int n_var;
  int var[NTAU]; /* tau index of each NLopt variable */
  double tau[NTAU];
  tdcr_step steps[TDCR_PLAN_MAX_STEPS];
  double* e0;    /* residual at the current point (n_res) */
  double* S;     /* last-step sensitivity at the current point (n_res x nt) */
  double* S_all; /* every step's sensitivity (n_res x n_step nt, chain.c) */
  tdcr_status fail;
  int done; /* phase 1 reached STOP_WORST */
  /* best of phase 1 */
  double best_f, best_worst, best_tau[NTAU];
  /* phase 2 */
  int sign;             /* +1 minimise the measure, -1 maximise */
  double cache_x[NTAU]; /* point of the cached evaluation */
  int cache_ok;         /* 1: e0, S, logm, dlogm belong to cache_x */
  tdcr_status cache_st;
  double logm, dlogm[TDCR_MAX_TENDONS], worst;
  double best2_obj, best2_tau[NTAU], best2_worst, best2_logm;
  nlopt_result last_reach; /* result of the last phase-1 run */
} refine_ctx;

static double tmax_of(const refine_ctx* c, int tau_index) {
  return c->run->g->tension_max[tau_index % c->nt];
}

static void set_tau(refine_ctx* c, const double* x) {
  for (int v = 0; v < c->n_var; v++) c->tau[c->var[v]] = x[v];
  planner_make_steps(c->run->r, c->run->g, c->st, c->tau, c->steps);
}

static double penalty(const refine_ctx* c, double* grad_tau) {
  double p = 0.0;
  for (int i = 0; i < c->n_tau; i++) {
    double tm = tmax_of(c, i);
    if (tm <= 0.0) continue;
    p += 0.5 * REG * (c->tau[i] / tm) * (c->tau[i] / tm);
    if (grad_tau) grad_tau[i] += REG * c->tau[i] / (tm * tm);
  }
  return p;
}

/* a failed solve ends the optimiser; the budget ending is reported too */
static double fail_stop(refine_ctx* c, tdcr_status st) {
  c->fail = st;
  nlopt_force_stop(c->opt);
  return HUGE_VAL;
}

/* d(residual)/d(tau_j) for an earlier step by a forward (or, at the upper
 * bound, backward) difference of re-solves; col gets n_res values. The
 * data is left at the perturbed run. Returns TDCR_OK or the solve status. */
static tdcr_status fd_column(refine_ctx* c, int j, double* col) {
  planner_runner* run = c->run;
  double t0 = c->tau[j], tm = tmax_of(c, j), h = 1e-4 * (tm > 1.0 ? tm : 1.0);
  if (t0 + h > tm) h = -h;
  c->tau[j] = t0 + h;
  planner_make_steps(run->r, run->g, c->st, c->tau, c->steps);
  tdcr_status st = planner_run(run, c->steps, c->st->n_step);
  c->tau[j] = t0;
  planner_make_steps(run->r, run->g, c->st, c->tau, c->steps);
  if (st) return st;
  planner_eval_residual(run);
  for (int i = 0; i < run->n_res; i++) col[i] = (run->e[i] - c->e0[i]) / h;
  return TDCR_OK;
}

/* ------------------------------------------------------------ phase 1 */

static double reach_objective(unsigned nv, const double* x, double* grad, void* data) {
  refine_ctx* c = data;
  planner_runner* run = c->run;
  int nr = run->n_res, nt = c->nt, k = c->st->n_step - 1;
  set_tau(c, x);
  tdcr_status st = planner_run(run, c->steps, c->st->n_step);
  if (st) return fail_stop(c, st);
  double worst = planner_eval_residual(run), f = 0.0;
  memcpy(c->e0, run->e, (size_t)nr * sizeof(double));
  for (int i = 0; i < nr; i++) f += 0.5 * c->e0[i] * c->e0[i];
  f += penalty(c, NULL);
  if (f < c->best_f) {
    c->best_f = f;
    c->best_worst = worst;
    memcpy(c->best_tau, c->tau, sizeof c->best_tau);
  }
  if (worst <= STOP_WORST) {
    c->done = 1;
    nlopt_force_stop(c->opt);
  }
  if (!grad || c->done) return f;
  double g_tau[NTAU] = {0}, col[TDCR_GOAL_MAX_TERMS * 3];
  int earlier = nv > 0 && c->var[0] < k * nt; /* variables in an earlier step */
  if (earlier && c->S_all &&
      planner_chain_sensitivity(planner_search_chain(c->s), run, c->steps, k + 1, c->S_all) ==
          TDCR_OK) {
    int nc = (k + 1) * nt; /* every step's tensions through the chain rule, no re-solve */
    for (int j = 0; j < nc; j++)
      for (int i = 0; i < nr; i++) g_tau[j] += c->e0[i] * c->S_all[i * nc + j];
    penalty(c, g_tau);
    for (unsigned v = 0; v < nv; v++) grad[v] = g_tau[c->var[v]];
    return f;
  }
  if ((st = planner_sensitivity(run, c->S))) return fail_stop(c, st);
  for (int t = 0; t < nt; t++)
    for (int i = 0; i < nr; i++) g_tau[k * nt + t] += c->e0[i] * c->S[i * nt + t];
  /* earlier steps (when the chain could not be used: a prefix evicted from
     the cache), last first: each perturbed run keeps the cached prefix */
  for (int v = (int)nv - 1; v >= 0; v--) {
    int j = c->var[v];
    if (j >= k * nt) continue;
    st = fd_column(c, j, col);
    if (st == TDCR_ENOPLAN) return fail_stop(c, st);
    if (st) continue; /* no difference there: leave that component 0 */
    for (int i = 0; i < nr; i++) g_tau[j] += c->e0[i] * col[i];
  }
  penalty(c, g_tau);
  for (unsigned v = 0; v < nv; v++) grad[v] = g_tau[c->var[v]];
  return f;
}

/* Set the common options; NLOPT_SUCCESS, or the first failing code. */
static nlopt_result setup(refine_ctx* c, nlopt_algorithm alg, double* lb, double* ub, int maxeval) {
  c->opt = nlopt_create(alg, (unsigned)c->n_var);
  if (!c->opt) return NLOPT_OUT_OF_MEMORY;
  double dx[NTAU];
  for (int v = 0; v < c->n_var; v++) {
    lb[v] = 0.0;
    ub[v] = tmax_of(c, c->var[v]);
    dx[v] = 0.05 * ub[v];
  }
  nlopt_result r = nlopt_set_lower_bounds(c->opt, lb);
  if (r == NLOPT_SUCCESS) r = nlopt_set_upper_bounds(c->opt, ub);
  if (r == NLOPT_SUCCESS) r = nlopt_set_initial_step(c->opt, dx);
  if (r == NLOPT_SUCCESS) r = nlopt_set_xtol_rel(c->opt, 1e-7);
  if (r == NLOPT_SUCCESS) r = nlopt_set_maxeval(c->opt, maxeval);
  return r;
}

/* What an NLopt run ended with, for the report: its result name, and for a
 * stop we forced, why (within tolerance, or the model's status). */
static void describe(char* buf, size_t sz, const char* phase, nlopt_result r, int within,
                     tdcr_status fail) {
  size_t n = strlen(buf);
  char why[64] = "";
  if (n + 1 >= sz) return;
  if (r == NLOPT_FORCED_STOP)
    snprintf(why, sizeof why, " (%s)", within ? "within tolerance" : tdcr_status_str(fail));
  snprintf(buf + n, sz - n, "%s%s: %s%s", n ? "; " : "", phase, nlopt_result_to_string(r), why);
}

static void clamp(double* x, const double* lb, const double* ub, int n) {
  for (int v = 0; v < n; v++) x[v] = x[v] < lb[v] ? lb[v] : (x[v] > ub[v] ? ub[v] : x[v]);
}

/* vars: every tension with a positive bound of steps first..k */
static void choose_vars(refine_ctx* c, int first_step) {
  c->n_var = 0;
  for (int i = first_step * c->nt; i < c->n_tau; i++)
    if (tmax_of(c, i) > 0.0) c->var[c->n_var++] = i;
}

/* Returns NLopt's result (NLOPT_SUCCESS without variables), or the code of
 * a setter that failed (then only the start is scored). */
static nlopt_result phase_reach(refine_ctx* c, int first_step, int maxeval) {
  double lb[NTAU], ub[NTAU], x[NTAU] = {0}, f = 0.0;
  choose_vars(c, first_step);
  memcpy(c->tau, c->best_tau, sizeof c->tau);
  if (c->n_var == 0) {
    reach_objective(0, x, NULL, c);
    return NLOPT_SUCCESS;
  }
  for (int v = 0; v < c->n_var; v++) x[v] = c->tau[c->var[v]];
  c->done = 0;
  nlopt_result r = setup(c, NLOPT_LD_SLSQP, lb, ub, maxeval);
  if (r == NLOPT_SUCCESS) r = nlopt_set_min_objective(c->opt, reach_objective, c);
  if (r == NLOPT_SUCCESS) {
    clamp(x, lb, ub, c->n_var);
    r = nlopt_optimize(c->opt, x, &f); /* any result: the best point seen is kept */
  } else {
    reach_objective((unsigned)c->n_var, x, NULL, c);
  }
  nlopt_destroy(c->opt);
  c->opt = NULL;
  return r;
}

/* ------------------------------------------------------------ phase 2 */

/* Solve at x (last-step tensions), with residual, sensitivity, log measure
 * and its gradient; cached per point, as NLopt asks for the objective and
 * the constraints separately. */
static tdcr_status eval2(refine_ctx* c, const double* x, int need_grad) {
  planner_runner* run = c->run;
  if (c->cache_ok && memcmp(x, c->cache_x, (size_t)c->n_var * sizeof(double)) == 0 &&
      (c->cache_ok > 1 || !need_grad))
    return c->cache_st;
  memcpy(c->cache_x, x, (size_t)c->n_var * sizeof(double));
  c->cache_ok = 1;
  set_tau(c, x);
  tdcr_cmi base, cmi;
  tdcr_status st = planner_run(run, c->steps, c->st->n_step);
  if (st == TDCR_OK) st = planner_cmi(run, &base);
  if (st == TDCR_OK) {
    c->worst = planner_eval_residual(run);
    memcpy(c->e0, run->e, (size_t)run->n_res * sizeof(double));
    c->logm = planner_log_measure(run->g, &base);
    if (!isfinite(c->logm)) st = TDCR_ENUMERIC;
  }
  if (st == TDCR_OK) st = planner_sensitivity(run, c->S);
  c->cache_st = st;
  if (st || !need_grad) return st;
  for (int v = 0; v < c->n_var; v++) {
    int j = c->var[v];
    double t0 = c->tau[j], tm = tmax_of(c, j), h = 1e-4 * (tm > 1.0 ? tm : 1.0);
    if (t0 + h > tm) h = -h;
    c->tau[j] = t0 + h;
    planner_make_steps(run->r, run->g, c->st, c->tau, c->steps);
    st = planner_run(run, c->steps, c->st->n_step);
    if (st == TDCR_OK) st = planner_cmi_near(run, &base, &cmi);
    c->tau[j] = t0;
    double lm = st == TDCR_OK ? planner_log_measure(run->g, &cmi) : (double)NAN;
    c->dlogm[v] = isfinite(lm) ? (lm - c->logm) / h : 0.0;
    if (st == TDCR_ENOPLAN) {
      c->cache_st = st;
      return st;
    }
  }
  planner_make_steps(run->r, run->g, c->st, c->tau, c->steps);
  c->cache_ok = 2;
  return TDCR_OK;
}

static int feasible(const refine_ctx* c) {
  const tdcr_goal* g = c->run->g;
  double lo = g->cmi_min > 0.0 ? log10(g->cmi_min) : -HUGE_VAL;
  double hi = isfinite(g->cmi_max) ? log10(g->cmi_max) : HUGE_VAL;
  return c->worst <= MARGIN && c->logm >= lo && c->logm <= hi;
}

static double stiff_objective(unsigned nv, const double* x, double* grad, void* data) {
  refine_ctx* c = data;
  tdcr_status st = eval2(c, x, grad != NULL);
  if (st) return fail_stop(c, st);
  double f = c->sign * c->logm;
  if (feasible(c) && f < c->best2_obj) {
    c->best2_obj = f;
    c->best2_worst = c->worst;
    c->best2_logm = c->logm;
    memcpy(c->best2_tau, c->tau, sizeof c->best2_tau);
  }
  if (grad)
    for (unsigned v = 0; v < nv; v++) grad[v] = c->sign * c->dlogm[v];
  return f;
}

/* m constraints: one per term (|e_j|^2 - MARGIN^2 <= 0), then the CMI
 * bounds (log10 cmi_min - log m <= 0, log m - log10 cmi_max <= 0) */
static void stiff_constraints(unsigned m, double* res, unsigned nv, const double* x, double* grad,
                              void* data) {
  refine_ctx* c = data;
  const tdcr_goal* g = c->run->g;
  int nt = c->nt, n_term = c->run->n_res / 3, k = c->st->n_step - 1;
  tdcr_status st = eval2(c, x, grad != NULL);
  if (st) {
    fail_stop(c, st);
    for (unsigned i = 0; i < m; i++) res[i] = HUGE_VAL;
    return;
  }
  for (int j = 0; j < n_term; j++) {
    const double* e = c->e0 + 3 * j;
    res[j] = e[0] * e[0] + e[1] * e[1] + e[2] * e[2] - MARGIN * MARGIN;
    if (!grad) continue;
    for (unsigned v = 0; v < nv; v++) {
      int t = c->var[v] - k * nt;
      double s = 0.0;
      for (int i = 0; i < 3; i++) s += 2.0 * e[i] * c->S[(3 * j + i) * nt + t];
      grad[j * nv + v] = s;
    }
  }
  unsigned b = (unsigned)n_term;
  double lo = g->cmi_min > 0.0 ? log10(g->cmi_min) : -1e300;
  double hi = isfinite(g->cmi_max) ? log10(g->cmi_max) : 1e300;
  res[b] = lo - c->logm;
  res[b + 1] = c->logm - hi;
  if (grad)
    for (unsigned v = 0; v < nv; v++) {
      grad[b * nv + v] = -c->dlogm[v];
      grad[(b + 1) * nv + v] = c->dlogm[v];
    }
}

/* Returns NLopt's result, or the code of the setter that failed: adding the
 * constraints fails (NLOPT_INVALID_ARGS) for an algorithm without them, and
 * then the phase does not run at all rather than ignore them. */
static nlopt_result phase_stiffness(refine_ctx* c, int maxeval) {
  double lb[NTAU], ub[NTAU], x[NTAU], f = 0.0, tol[TDCR_GOAL_MAX_TERMS + 2];
  int k = c->st->n_step - 1;
  unsigned m = (unsigned)(c->run->n_res / 3 + 2);
  choose_vars(c, k);
  memcpy(c->tau, c->best_tau, sizeof c->tau);
  if (c->n_var == 0) return NLOPT_SUCCESS;
  for (int v = 0; v < c->n_var; v++) x[v] = c->tau[c->var[v]];
  for (unsigned i = 0; i < m; i++) tol[i] = 1e-8;
  c->cache_ok = 0;
  c->best2_obj = HUGE_VAL;
  c->fail = TDCR_OK;
  nlopt_result r = setup(c, NLOPT_LD_SLSQP, lb, ub, maxeval);
  if (r == NLOPT_SUCCESS) r = nlopt_set_min_objective(c->opt, stiff_objective, c);
  if (r == NLOPT_SUCCESS)
    r = nlopt_add_inequality_mconstraint(c->opt, m, stiff_constraints, c, tol);
  if (r == NLOPT_SUCCESS) r = nlopt_set_ftol_abs(c->opt, 1e-4);
  if (r == NLOPT_SUCCESS) {
    clamp(x, lb, ub, c->n_var);
    /* the start is scored first, so a failed run still has a feasible best */
    (void)stiff_objective((unsigned)c->n_var, x, NULL, c);
    r = nlopt_optimize(c->opt, x, &f);
  }
  nlopt_destroy(c->opt);
  c->opt = NULL;
  return r;
}

/* Phase 1 can stop in a local minimum: gravity makes the decoupled
 * surrogate's guess for the earlier steps too strong (a bend under its own
 * weight needs less tension), and the optimiser then trades the frozen
 * portions against the last step. If the shape is still off (but within a
 * few tolerances: farther off, the structure itself is wrong), restart from
 * the best point with the earlier steps' tensions scaled (the last step's
 * for a one-step plan), keeping whichever end is best. */
static void restarts(refine_ctx* c) {
  static const double factor[] = {0.5, 0.25, 1.5, 0.0};
  int n = c->st->n_step > 1 ? (c->st->n_step - 1) * c->nt : c->nt;
  /* far off, the structure cannot do it; once another plan reached the
   * goal, only a near miss is worth the solves */
  double limit = c->run->reached_any ? RESTART_REACHED : RESTART_WORST;
  if (!(c->best_worst <= limit)) return;
  for (int rs = 0; rs < 4 && !c->done && c->best_worst > 1.0 && !c->run->stopped; rs++) {
    double keep[NTAU], keep_f = c->best_f, keep_w = c->best_worst;
    memcpy(keep, c->best_tau, sizeof keep);
    for (int i = 0; i < n; i++) c->best_tau[i] *= factor[rs];
    c->best_f = HUGE_VAL;
    c->fail = TDCR_OK;
    c->last_reach = phase_reach(c, 0, 40);
    if (!(c->best_f < keep_f)) {
      memcpy(c->best_tau, keep, sizeof keep);
      c->best_f = keep_f;
      c->best_worst = keep_w;
    }
  }
}

/* ------------------------------------------------------------ reach record */

static void reach_use(refine_ctx* c, const planner_reach* e) {
  c->best_f = e->best_f;
  c->best_worst = e->best_worst;
  memcpy(c->best_tau, e->best_tau, sizeof c->best_tau);
  c->done = e->done;
  c->fail = e->fail;
  c->last_reach = (nlopt_result)e->last_reach;
}

/* Record c's reach phase from start (memo.c); cut short by the budget, it
 * is not the phase's result and is not recorded. */
static void reach_record(refine_ctx* c, const double* start) {
  if (c->run->stopped) return;
  planner_reach e;
  memset(&e, 0, sizeof e);
  e.best_f = c->best_f;
  e.best_worst = c->best_worst;
  memcpy(e.best_tau, c->best_tau, sizeof e.best_tau);
  e.done = c->done;
  e.fail = c->fail;
  e.last_reach = (int)c->last_reach;
  planner_reach_add(c->memo, c->st, start, c->n_tau, c->run->reached_any, &e);
}

/* phase 1, the last step alone first (cheap: gradients without re-solves),
 * then every step if the shape is still off; then the restarts */
static void reach(refine_ctx* c, const double* start) {
  const planner_reach* e = planner_reach_find(c->memo, c->st, start, c->n_tau, c->run->reached_any);
  if (e) {
    reach_use(c, e);
    return;
  }
  c->last_reach = phase_reach(c, c->st->n_step - 1, 40);
  if (!c->done && c->st->n_step > 1 && !c->run->stopped) {
    c->fail = TDCR_OK;
    c->last_reach = phase_reach(c, 0, 60);
  }
  restarts(c);
  reach_record(c, start);
}

/* ------------------------------------------------------------ driver */

static void refine_body(planner_search* s, const planner_structure* st, const double* tau,
                        double* S_all, planner_refined* out) {
  planner_runner* run = &s->run;
  const tdcr_goal* g = run->g;
  refine_ctx c;
  memset(&c, 0, sizeof c);
  double e0[TDCR_GOAL_MAX_TERMS * 3], S[TDCR_GOAL_MAX_TERMS * 3 * TDCR_MAX_TENDONS];
  c.s = s;
  c.run = run;
  c.memo = s->memo;
  c.st = st;
  c.nt = run->r->n_tendon;
  c.n_tau = st->n_step * c.nt;
  c.e0 = e0;
  c.S = S;
  c.S_all = S_all;
  c.best_f = HUGE_VAL;
  c.best_worst = HUGE_VAL;
  memcpy(c.best_tau, tau, (size_t)c.n_tau * sizeof(double));
  memset(out, 0, sizeof *out);
  out->measure = (double)NAN;

  reach(&c, tau);
  describe(out->optimizer, sizeof out->optimizer, "reach", c.last_reach, c.done, c.fail);
  memcpy(out->tau, c.best_tau, sizeof out->tau);
  out->worst = c.best_worst;
  out->status = isfinite(c.best_worst) ? TDCR_OK : (c.fail ? c.fail : TDCR_ENOCONV);
  if (out->status) return;

  /* CMI at the phase-1 point, whose state is kept for the structures that
   * extend this one by a step */
  tdcr_cmi cmi;
  memcpy(out->tau_reach, c.best_tau, sizeof out->tau_reach);
  planner_make_steps(run->r, g, st, c.best_tau, c.steps);
  if (planner_run(run, c.steps, st->n_step) == TDCR_OK) {
    planner_pin(run, c.steps, st->n_step);
    if (planner_cmi(run, &cmi) == TDCR_OK) out->measure = planner_log_measure(g, &cmi);
  }
  double lo = g->cmi_min > 0.0 ? log10(g->cmi_min) : -HUGE_VAL;
  double hi = isfinite(g->cmi_max) ? log10(g->cmi_max) : HUGE_VAL;
  out->cmi_ok = out->measure >= lo && out->measure <= hi;

  /* phase 2 */
  c.sign = g->objective == TDCR_OBJECTIVE_MAX_CMI ? -1 : 1;
  int want = g->objective != TDCR_OBJECTIVE_NONE;
  if (!want && !out->cmi_ok && isfinite(out->measure)) {
    want = 1; /* no objective, but outside the bounds: push towards them */
    c.sign = out->measure > hi ? 1 : -1;
  }
  if (!want || out->worst > 1.0 || run->stopped) return;
  nlopt_result r2 = phase_stiffness(&c, 40);
  describe(out->optimizer, sizeof out->optimizer, "cmi", r2, 0, c.fail);
  if (c.best2_obj < HUGE_VAL) {
    memcpy(out->tau, c.best2_tau, sizeof out->tau);
    out->worst = c.best2_worst;
    out->measure = c.best2_logm;
    out->cmi_ok = out->measure >= lo && out->measure <= hi;
  }
}

/* S_all is nullable: without it, earlier steps' gradients come from
 * differences of re-solves */
static void refine_from(planner_search* s, const planner_structure* st, const double* tau,
                        planner_refined* out) {
  double* S_all = malloc((size_t)(TDCR_GOAL_MAX_TERMS * 3) * NTAU * sizeof(double));
  refine_body(s, st, tau, S_all, out);
  free(S_all);
}

/* ------------------------------------------------------------ oracle */

/* 1 if refinement a is better than b for the goal: within tolerance and
 * bounds first, then the objective's measure, then the closer shape. */
static int better(const tdcr_goal* g, const planner_refined* a, const planner_refined* b) {
  int ra = a->status == TDCR_OK && a->worst <= 1.0 && a->cmi_ok;
  int rb = b->status == TDCR_OK && b->worst <= 1.0 && b->cmi_ok;
  if (ra != rb) return ra;
  if (ra && g->objective != TDCR_OBJECTIVE_NONE && isfinite(a->measure) && isfinite(b->measure))
    return g->objective == TDCR_OBJECTIVE_MAX_CMI ? a->measure > b->measure
                                                  : a->measure < b->measure;
  return a->worst < b->worst;
}

/* A seed per structure, so that the oracle's starts do not depend on the
 * order in which structures are refined. */
static unsigned long structure_seed(unsigned long seed, const planner_structure* st) {
  uint64_t h = 1469598103934665603ull ^ seed;
  for (int k = 0; k < st->n_step; k++)
    for (int j = 0; j < st->n_lock[k]; j++)
      h = (h ^ (uint64_t)(st->lock[k][j] + 1 + 97 * k)) * 1099511628211ull;
  return (unsigned long)h;
}

void planner_refine(planner_search* s, const planner_structure* st, const double* tau,
                    planner_refined* out) {
  planner_runner* run = &s->run;
  const tdcr_goal* g = run->g;
  refine_from(s, st, tau, out);
  if (!g->exhaustive) return;
  /* the oracle: more starts, uniform in the tension box, the best kept */
  tdcr_rng rng;
  tdcr_rng_seed(&rng, structure_seed(g->seed, st));
  int nt = run->r->n_tendon, n_tau = st->n_step * nt;
  for (int k = 1; k < g->multistart && !run->stopped; k++) {
    double t[NTAU] = {0};
    planner_refined o2;
    for (int i = 0; i < n_tau; i++) t[i] = g->tension_max[i % nt] * tdcr_rng_uniform(&rng);
    refine_from(s, st, t, &o2);
    if (better(g, &o2, out)) *out = o2;
  }
}
