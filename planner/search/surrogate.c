/* surrogate.c: the decoupled model that scores lock-sequence structures
 * and gives the full model its initial tensions.
 *
 * With gravity and friction off the portions decouple (paper VI-A): a free
 * subsegment j bends with the curvature of the tendon moments,
 *   kappa_j = r_d / (E (I_c + n_b I_b)) sum_{k: end_k >= j} T_k (cos psi_k, sin psi_k),
 * T_k the tension with pretension (small-deflection beam, as the paper's
 * tau estimate of VI-C), and a locked portion holds the bending-angle
 * vector it had when it formed, spread evenly over its subsegments (the
 * model holds only the portion's total, and with uniform tendon moments its
 * curvature becomes uniform). A step is then a few vector sums and the
 * shape one pass of the kinematics (tdcr_forward on a scratch data): no
 * equilibrium solve. Twist is zero.
 *
 * The fit minimises the squared scaled residual of the goal plus a small
 * tension penalty (the common mode of the tensions does not bend the robot,
 * so without it the minimiser would be a flat valley) with NLopt's BOBYQA
 * inside the tension bounds. Tendons whose bound is 0 are not variables.
 * When equal tensions provably do not bend the surrogate, the common mode
 * is removed from the result (the lowest tension of each step becomes 0).
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <nlopt.h>

#include "search_internal.h"

#define REG 1e-4 /* weight of sum (tau / tau_max)^2 next to the scaled residual */

struct planner_surrogate {
  const tdcr_robot* r;
  const tdcr_goal* g;
  tdcr_data* d; /* scratch: only d->q, d->pos, d->rot are used */
  double gain;  /* r_d / EI_eff, 1/(N m) */
  double tcos[TDCR_MAX_TENDONS], tsin[TDCR_MAX_TENDONS]; /* cos, sin of each tendon's angle:
                                                      simulate runs per BOBYQA evaluation, and
                                                      libm's trig was a sixth of a plan's time */
  int common_mode_free; /* equal tensions on all tendons do not bend (all end at one disk,
                           directions sum to zero) */
  double* kap;          /* current bending curvature, 2 per subsegment, 1/m */
  double* e;            /* scaled residual */
  const planner_structure* st;
  int n_var;
  int var[TDCR_PLAN_MAX_STEPS * TDCR_MAX_TENDONS]; /* tau index of each variable */
  double* tau;                                     /* full tension vector being evaluated */
  double best_f;
  double best_x[TDCR_PLAN_MAX_STEPS * TDCR_MAX_TENDONS];
};

planner_surrogate* planner_surrogate_create(const tdcr_robot* r, const tdcr_goal* g) {
  planner_surrogate* s = calloc(1, sizeof *s);
  if (!s) return NULL;
  s->r = r;
  s->g = g;
  s->gain = r->pitch_tendon / (r->EI_c + r->n_backbone * r->EI_b);
  double sx = 0.0, sy = 0.0;
  s->common_mode_free = 1;
  for (int k = 0; k < r->n_tendon; k++) {
    s->tcos[k] = cos(r->tendon_angle[k]);
    s->tsin[k] = sin(r->tendon_angle[k]);
    sx += s->tcos[k];
    sy += s->tsin[k];
    if (r->tendon_end[k] != r->tendon_end[0]) s->common_mode_free = 0;
  }
  if (fabs(sx) > 1e-9 || fabs(sy) > 1e-9) s->common_mode_free = 0;
  s->d = tdcr_data_create(r);
  s->kap = malloc((size_t)(2 * (r->n_disk + 1)) * sizeof(double));
  int nr = planner_n_residual(g);
  s->e = malloc((size_t)(nr > 0 ? nr : 1) * sizeof(double));
  if (!s->d || !s->kap || !s->e) {
    planner_surrogate_destroy(s);
    return NULL;
  }
  return s;
}

void planner_surrogate_destroy(planner_surrogate* s) {
  if (!s) return;
  tdcr_data_destroy(s->d);
  free(s->kap);
  free(s->e);
  free(s);
}

typedef struct sur_portion {
  int p, q;
  double theta[2]; /* bending-angle vector, rad */
} sur_portion;

/* Final curvatures of structure st under tensions tau into s->d->q. */
static void simulate(planner_surrogate* s, const planner_structure* st, const double* tau) {
  const tdcr_robot* r = s->r;
  int n = r->n_disk, nt = r->n_tendon, n_old = 0;
  double l = r->seg_length;
  sur_portion old[TDCR_MAX_LOCKS], cur[TDCR_MAX_LOCKS];
  memset(s->kap, 0, (size_t)(2 * (n + 1)) * sizeof(double));
  for (int i = 0; i < st->n_step; i++) {
    const int* L = st->lock[i];
    int n_cur = 0;
    for (int a = 0; a + 1 < st->n_lock[i]; a++) {
      sur_portion* po = &cur[n_cur++];
      po->p = L[a];
      po->q = L[a + 1];
      int kept = 0;
      for (int b = 0; b < n_old && !kept; b++)
        if (old[b].p == po->p && old[b].q == po->q) {
          memcpy(po->theta, old[b].theta, sizeof po->theta);
          kept = 1;
        }
      if (!kept) {
        po->theta[0] = po->theta[1] = 0.0;
        for (int j = po->p + 1; j <= po->q; j++) {
          po->theta[0] += s->kap[2 * j] * l;
          po->theta[1] += s->kap[2 * j + 1] * l;
        }
      }
    }
    const double* T = tau + i * nt;
    for (int j = 1; j <= n; j++) {
      double cx = 0.0, cy = 0.0;
      for (int k = 0; k < nt; k++)
        if (r->tendon_end[k] >= j) {
          double Tk = T[k] + r->pretension;
          cx += Tk * s->tcos[k];
          cy += Tk * s->tsin[k];
        }
      s->kap[2 * j] = s->gain * cx;
      s->kap[2 * j + 1] = s->gain * cy;
    }
    for (int a = 0; a < n_cur; a++) {
      double len = (cur[a].q - cur[a].p) * l;
      for (int j = cur[a].p + 1; j <= cur[a].q; j++) {
        s->kap[2 * j] = cur[a].theta[0] / len;
        s->kap[2 * j + 1] = cur[a].theta[1] / len;
      }
    }
    memcpy(old, cur, (size_t)n_cur * sizeof(sur_portion));
    n_old = n_cur;
  }
  for (int j = 1; j <= n; j++) {
    s->d->q[3 * (j - 1)] = s->kap[2 * j];
    s->d->q[3 * (j - 1) + 1] = s->kap[2 * j + 1];
    s->d->q[3 * (j - 1) + 2] = 0.0;
  }
  tdcr_forward(r, s->d);
}

static double objective(unsigned nv, const double* x, double* grad, void* data) {
  planner_surrogate* s = data;
  const tdcr_goal* g = s->g;
  (void)grad; /* BOBYQA is derivative-free */
  for (unsigned v = 0; v < nv; v++) s->tau[s->var[v]] = x[v];
  simulate(s, s->st, s->tau);
  planner_residual(g, s->d->pos, s->d->rot, s->r->n_disk, s->e);
  double f = 0.0;
  int nr = planner_n_residual(g), nt = s->r->n_tendon;
  for (int i = 0; i < nr; i++) f += s->e[i] * s->e[i];
  for (unsigned v = 0; v < nv; v++) {
    double tm = g->tension_max[s->var[v] % nt];
    f += REG * (x[v] / tm) * (x[v] / tm);
  }
  if (!isfinite(f)) f = HUGE_VAL;
  if (f < s->best_f) {
    s->best_f = f;
    memcpy(s->best_x, x, nv * sizeof(double));
  }
  return f;
}

/* One bounded BOBYQA run from x (in place: the best point seen). */
static void fit_once(planner_surrogate* s, double* x) {
  const tdcr_goal* g = s->g;
  int nv = s->n_var, nt = s->r->n_tendon;
  double lb[TDCR_PLAN_MAX_STEPS * TDCR_MAX_TENDONS], ub[TDCR_PLAN_MAX_STEPS * TDCR_MAX_TENDONS];
  double dx[TDCR_PLAN_MAX_STEPS * TDCR_MAX_TENDONS];
  for (int v = 0; v < nv; v++) {
    lb[v] = 0.0;
    ub[v] = g->tension_max[s->var[v] % nt];
    dx[v] = 0.2 * ub[v];
    if (x[v] < lb[v]) x[v] = lb[v];
    if (x[v] > ub[v]) x[v] = ub[v];
  }
  s->best_f = HUGE_VAL;
  memcpy(s->best_x, x, (size_t)nv * sizeof(double));
  nlopt_opt opt = nlopt_create(NLOPT_LN_BOBYQA, (unsigned)nv);
  double f = HUGE_VAL;
  if (opt && nlopt_set_min_objective(opt, objective, s) == NLOPT_SUCCESS &&
      nlopt_set_lower_bounds(opt, lb) == NLOPT_SUCCESS &&
      nlopt_set_upper_bounds(opt, ub) == NLOPT_SUCCESS &&
      nlopt_set_initial_step(opt, dx) == NLOPT_SUCCESS &&
      nlopt_set_xtol_rel(opt, 1e-6) == NLOPT_SUCCESS &&
      nlopt_set_ftol_abs(opt, 1e-10) == NLOPT_SUCCESS &&
      nlopt_set_maxeval(opt, 30 * nv + 100) == NLOPT_SUCCESS) {
    /* any return code is acceptable here: the best point seen is kept, and
     * a failed run (e.g. NLOPT_ROUNDOFF_LIMITED) just scores worse */
    (void)nlopt_optimize(opt, x, &f);
  } else {
    (void)objective((unsigned)nv, x, NULL, s); /* at least score the start */
  }
  nlopt_destroy(opt);
  memcpy(x, s->best_x, (size_t)nv * sizeof(double));
}

/* Stage 1 of a child's fit: only the last step's tensions, from the warm
 * start tau (the parent's tensions, its last step repeated, which already
 * keep the parent's shape). 1 if that reaches the target (every term within
 * its tolerance): the full fit is then skipped. full and best as in
 * planner_surrogate_fit; s->var is restored to every variable. */
static int last_step_fit(planner_surrogate* s, const planner_structure* st, const double* tau,
                         double* best, double* best_f) {
  const tdcr_goal* g = s->g;
  int nt = s->r->n_tendon, n_tau = st->n_step * nt, n_all = s->n_var;
  int var_all[TDCR_PLAN_MAX_STEPS * TDCR_MAX_TENDONS];
  double x[TDCR_MAX_TENDONS] = {0};
  memcpy(var_all, s->var, (size_t)n_all * sizeof(int));
  memcpy(s->tau, tau, (size_t)n_tau * sizeof(double));
  s->n_var = 0;
  for (int v = 0; v < n_all; v++)
    if (var_all[v] >= (st->n_step - 1) * nt) {
      x[s->n_var] = tau[var_all[v]];
      s->var[s->n_var++] = var_all[v];
    }
  if (s->n_var > 0) fit_once(s, x);
  (void)objective((unsigned)s->n_var, x, NULL, s); /* s->tau at the stage's best */
  memcpy(s->var, var_all, (size_t)n_all * sizeof(int));
  s->n_var = n_all;
  double xa[TDCR_PLAN_MAX_STEPS * TDCR_MAX_TENDONS];
  for (int v = 0; v < n_all; v++) xa[v] = s->tau[var_all[v]];
  double f = objective((unsigned)n_all, xa, NULL, s); /* the full objective, comparable */
  if (f < *best_f) {
    *best_f = f;
    memcpy(best, s->tau, (size_t)n_tau * sizeof(double));
  }
  return planner_residual_worst(g, s->e) <= 1.0;
}

double planner_surrogate_fit(planner_surrogate* s, const planner_structure* st, double* tau,
                             int n_random, tdcr_rng* rng, double* worst) {
  const tdcr_goal* g = s->g;
  int nt = s->r->n_tendon, n_tau = st->n_step * nt;
  double full[TDCR_PLAN_MAX_STEPS * TDCR_MAX_TENDONS], x[TDCR_PLAN_MAX_STEPS * TDCR_MAX_TENDONS];
  double best[TDCR_PLAN_MAX_STEPS * TDCR_MAX_TENDONS], best_f = HUGE_VAL;
  s->st = st;
  s->tau = full;
  s->n_var = 0;
  for (int i = 0; i < n_tau; i++) {
    full[i] = 0.0;
    if (g->tension_max[i % nt] > 0.0) s->var[s->n_var++] = i;
  }
  memcpy(best, tau, (size_t)n_tau * sizeof(double));
  if (st->n_step > 1 && last_step_fit(s, st, tau, best, &best_f)) n_random = -1;
  for (int start = 0; start <= n_random; start++) {
    for (int v = 0; v < s->n_var; v++) {
      double tm = g->tension_max[s->var[v] % nt];
      x[v] = start == 0 ? tau[s->var[v]] : tm * tdcr_rng_uniform(rng);
    }
    if (s->n_var > 0) fit_once(s, x);
    double f = objective((unsigned)s->n_var, x, NULL, s);
    if (f < best_f) {
      best_f = f;
      memcpy(best, full, (size_t)n_tau * sizeof(double));
    }
  }
  memcpy(tau, best, (size_t)n_tau * sizeof(double));
  if (s->common_mode_free)
    for (int i = 0; i < st->n_step; i++) { /* the lowest tensions that bend the same */
      double m = HUGE_VAL;
      for (int k = 0; k < nt; k++) m = tau[i * nt + k] < m ? tau[i * nt + k] : m;
      for (int k = 0; k < nt; k++) tau[i * nt + k] -= m;
    }
  simulate(s, st, tau);
  planner_residual(g, s->d->pos, s->d->rot, s->r->n_disk, s->e);
  if (worst) *worst = planner_residual_worst(g, s->e);
  return best_f;
}
