/* chain.c: the sensitivity of the final shape to the tensions of every
 * step of a sequence, by the chain rule through the steps (no re-solve).
 *
 * Step k's equilibrium x_k solves F_k(x_k; tau_k, theta_k) = 0, where
 * theta_k are the targets of its locked portions. A portion that step k
 * keeps from step k-1 keeps its targets; one it forms (or merges) records
 * them from the previous equilibrium: theta_P = c_P(q_{k-1})
 * (tdcr_portion_measure). Nothing else of the previous state enters F_k:
 * the previous equilibrium is only the solver's start, and the friction
 * direction is discrete. So, with G_k = dq_k / dtau (all steps' tensions),
 *   dx_k = -J_k^-1 (dF_k/dtau_k dtau_k + sum_P dF_k/dtheta_P dtheta_P),
 *   dtheta_P = dc_P/dq (q_{f-1}) G_{f-1}   (f: the step that formed P),
 * and F is affine in tau (each tension's column is one residual difference
 * with a unit step) and linear in theta, which only the portion's own rows
 * see (tdcr_portion_target_jacobian). The cost per step is one analytic
 * Jacobian, one LU and a few residuals, against re-solving steps i..k for
 * every tension of an earlier step i with forward differences (refine.c
 * used to: 42 solves per gradient for 5 steps with 3 tendons). Checked
 * against central differences of re-solves in tests/planner/search/test_shape.c.
 *
 * The snapshots of every prefix come from the runner's cache, which
 * planner_run has just filled; if one was evicted the caller falls back to
 * differences (TDCR_ENOPLAN here).
 */
#include <stdlib.h>
#include <string.h>

#include "search_internal.h"

struct planner_chain {
  tdcr_data* d; /* scratch: the states of the prefixes */
  int n3, ncol_max, n_max, n_portion_max;
  double *G, *Gn;  /* dq/dtau of the previous and the current step, ncol columns of n3 */
  double *D, *Dn;  /* dtheta/dtau of the previous and the current portions, 3 x ncol each */
  double* R;       /* right-hand sides, ncol columns of N */
  double *J, *dc;  /* Jacobian (N x N); dc/dq of each lock pair of a step (3 x n3 each) */
  double *f0, *f1; /* residuals (N) */
  int* piv;
};

void planner_chain_destroy(planner_chain* c) {
  if (!c) return;
  tdcr_data_destroy(c->d);
  free(c->G);
  free(c->Gn);
  free(c->D);
  free(c->Dn);
  free(c->R);
  free(c->J);
  free(c->dc);
  free(c->f0);
  free(c->f1);
  free(c->piv);
  free(c);
}

planner_chain* planner_chain_create(const tdcr_robot* r) {
  planner_chain* c = calloc(1, sizeof *c);
  if (!c) return NULL;
  c->n3 = 3 * r->n_disk;
  c->ncol_max = TDCR_PLAN_MAX_STEPS * r->n_tendon;
  c->n_portion_max = r->n_lock > 1 ? r->n_lock - 1 : 1;
  c->n_max = c->n3 + 3 * c->n_portion_max;
  size_t g = (size_t)c->n3 * (size_t)c->ncol_max, dd = (size_t)(3 * c->n_portion_max * c->ncol_max);
  c->d = tdcr_data_create(r);
  c->G = malloc(g * sizeof(double));
  c->Gn = malloc(g * sizeof(double));
  c->D = malloc(dd * sizeof(double));
  c->Dn = malloc(dd * sizeof(double));
  c->R = malloc((size_t)c->n_max * (size_t)c->ncol_max * sizeof(double));
  c->J = malloc((size_t)c->n_max * (size_t)c->n_max * sizeof(double));
  c->dc = malloc((size_t)(3 * c->n_portion_max) * (size_t)c->n3 * sizeof(double));
  c->f0 = malloc((size_t)c->n_max * sizeof(double));
  c->f1 = malloc((size_t)(2 * c->n_max) * sizeof(double)); /* f1, then x */
  c->piv = malloc((size_t)c->n_max * sizeof(int));
  if (!c->d || !c->G || !c->Gn || !c->D || !c->Dn || !c->R || !c->J || !c->dc || !c->f0 || !c->f1 ||
      !c->piv) {
    planner_chain_destroy(c);
    return NULL;
  }
  return c;
}

/* the unknowns of d's equilibrium: q, then the portions' moments */
static void state_x(const tdcr_robot* r, const tdcr_data* d, double* x) {
  int n3 = 3 * r->n_disk;
  memcpy(x, d->q, (size_t)n3 * sizeof(double));
  for (int p = 0; p < d->n_portion; p++)
    memcpy(x + n3 + 3 * p, d->portion[p].moment, 3 * sizeof(double));
}

/* dtheta/dtau of every portion of step k's data (c->d) into c->Dn: kept
 * from the previous step's portions (prev[0..n_prev), rows in c->D), or
 * formed from the previous equilibrium, where dcq_formed holds dc/dq of
 * step k's i-th lock pair (3 x n3 each). */
static void portion_rows(planner_chain* c, const tdcr_portion* prev, int n_prev, const tdcr_data* d,
                         int ncol, const double* dcq_formed) {
  for (int i = 0; i < d->n_portion; i++) {
    double* out = c->Dn + (size_t)(3 * i) * ncol;
    int kept = -1;
    for (int j = 0; j < n_prev && kept < 0; j++)
      if (prev[j].p == d->portion[i].p && prev[j].q == d->portion[i].q) kept = j;
    if (kept >= 0) {
      memcpy(out, c->D + (size_t)(3 * kept) * ncol, (size_t)(3 * ncol) * sizeof(double));
      continue;
    }
    const double* dcq = dcq_formed + (size_t)(3 * i) * c->n3; /* 3 x n3 */
    for (int a = 0; a < 3; a++)
      for (int col = 0; col < ncol; col++) {
        const double* g = c->G + (size_t)col * c->n3;
        double s = 0.0;
        for (int q = 0; q < c->n3; q++) s += dcq[a * c->n3 + q] * g[q];
        out[a * ncol + col] = s;
      }
  }
}

/* Right-hand sides of step k (index k, 0-based) at c->d's equilibrium:
 * the unit-tension columns of step k and the portions' chained columns. */
static tdcr_status step_rhs(planner_chain* c, const tdcr_robot* r, int k, int ncol, int N) {
  tdcr_data* d = c->d;
  int nt = r->n_tendon;
  double* x = c->f1 + c->n_max; /* the unknowns, after f1 */
  state_x(r, d, x);
  tdcr_status st = tdcr_residual(r, d, x, c->f0);
  if (st) return st;
  memset(c->R, 0, (size_t)N * (size_t)ncol * sizeof(double));
  for (int t = 0; t < nt; t++) { /* F is affine in the tensions: a unit step is exact */
    double t0 = d->tension[t];
    d->tension[t] = t0 + 1.0;
    st = tdcr_residual(r, d, x, c->f1);
    d->tension[t] = t0;
    if (st) return st;
    double* col = c->R + (size_t)(k * nt + t) * N;
    for (int i = 0; i < N; i++) col[i] = c->f1[i] - c->f0[i];
  }
  int n3 = 3 * r->n_disk;
  for (int p = 0; p < d->n_portion; p++) { /* only the portion's own rows see its targets */
    double B[9];
    tdcr_portion_target_jacobian(r, d, p, B);
    for (int a = 0; a < 3; a++) {
      const double* dth = c->Dn + (size_t)(3 * p + a) * ncol;
      for (int col = 0; col < ncol; col++) {
        if (dth[col] == 0.0) continue;
        double* out = c->R + (size_t)col * N + n3 + 3 * p;
        for (int i = 0; i < 3; i++) out[i] += B[3 * i + a] * dth[col];
      }
    }
  }
  return TDCR_OK;
}

tdcr_status planner_chain_sensitivity(planner_chain* c, planner_runner* run, const tdcr_step* steps,
                                      int n, double* S) {
  const tdcr_robot* r = run->r;
  if (!c) return TDCR_ENOMEM; /* the context could not make it */
  tdcr_data* d = c->d;
  int nt = r->n_tendon, ncol = n * nt, n3 = c->n3, n_prev = 0;
  tdcr_portion prev[TDCR_MAX_LOCKS];
  tdcr_status st = TDCR_OK;
  memset(c->G, 0, (size_t)n3 * (size_t)ncol * sizeof(double)); /* G_0: the straight start */
  tdcr_state_restore(r, d, run->start);
  for (int k = 0; k < n && st == TDCR_OK; k++) {
    const tdcr_state* sk = planner_cached_state(run, steps, k + 1);
    if (!sk) return TDCR_ENOPLAN;
    /* d holds x_{k-1}: dc/dq there of every lock pair of step k (those it
       forms record their targets here) */
    for (int i = 0; i + 1 < steps[k].n_lock; i++) {
      double cc[3];
      tdcr_portion_measure(r, d, steps[k].lock[i], steps[k].lock[i + 1], cc,
                           c->dc + (size_t)(3 * i) * n3);
    }
    tdcr_state_restore(r, d, sk);
    d->converged = 1;
    portion_rows(c, prev, n_prev, d, ncol, c->dc);
    int N = tdcr_n_unknown(r, d);
    if ((st = tdcr_linearize(r, d, r->n_disk, c->J, NULL, NULL))) break;
    if ((st = step_rhs(c, r, k, ncol, N))) break;
    if (tdcr_lu_factor(c->J, N, c->piv) != 0) return TDCR_ENUMERIC;
    int live = (k + 1) * nt; /* later steps' tensions do not move x_k yet */
    for (int col = 0; col < live; col++) {
      double* v = c->R + (size_t)col * N;
      tdcr_lu_solve(c->J, N, c->piv, v);
      double* g = c->Gn + (size_t)col * n3;
      for (int i = 0; i < n3; i++) g[i] = -v[i];
    }
    memset(c->Gn + (size_t)live * n3, 0, (size_t)(ncol - live) * n3 * sizeof(double));
    double* t = c->G;
    c->G = c->Gn;
    c->Gn = t;
    t = c->D;
    c->D = c->Dn;
    c->Dn = t;
    n_prev = d->n_portion;
    memcpy(prev, d->portion, (size_t)n_prev * sizeof(tdcr_portion));
  }
  if (st) return st;
  planner_kinematic_jacobian(run); /* de/dq at run->d, the final equilibrium */
  for (int i = 0; i < run->n_res; i++)
    for (int col = 0; col < ncol; col++) {
      const double* g = c->G + (size_t)col * n3;
      double s = 0.0;
      for (int q = 0; q < n3; q++) s += run->dedq[i * n3 + q] * g[q];
      S[i * ncol + col] = s;
    }
  return TDCR_OK;
}
