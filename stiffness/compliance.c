/* compliance.c: the tip compliance matrix of an equilibrium.
 *
 * Analytic path: at an equilibrium F(x, w) = 0 (x = curvatures and internal
 * moments, w = tip wrench), a small wrench dw moves the unknowns by
 * dx = -J^-1 B dw (J = dF/dx, B = dF/dw), and the tip pose by P dx, so
 * C = -P J^-1 B. J, B, P come from tdcr_linearize; J is factorised once (LU
 * with partial pivoting: tdcr_lu_factor, the model's kernel) and solved for
 * the six columns of B. Tensions, friction directions and the portions'
 * recorded values are part of F and stay fixed, as docs/conventions.md asks.
 *
 * Finite-difference path (tests): central differences of equilibria
 * re-solved with +-h of each wrench component added as a load on the tip
 * disk. Its error is O(h^2) (curvature of the load-displacement map) plus
 * the solver's residual tolerance times the compliance, divided by h.
 *
 * Invariant: all memory of this module is allocated in
 * tdcr_compliance_work_create; tdcr_compliance, the model's tdcr_linearize
 * and the CMI's Jacobi SVD allocate nothing (tdcr_math.h says why the LU
 * is not GSL's); with N ~ 50-100 unknowns the O(N^3/3) loop is small next
 * to tdcr_linearize, and it skips zero entries of the sparse J.
 */
#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "stiffness_internal.h"
#include "tdcr_math.h"

/* ------------------------------------------------------------ helpers */

tdcr_status stiffness_gsl_status(int gsl_status) {
  switch (gsl_status) {
    case GSL_SUCCESS:
      return TDCR_OK;
    case GSL_ENOMEM:
      return TDCR_ENOMEM;
    case GSL_EINVAL:
    case GSL_EBADLEN:
    case GSL_ENOTSQR:
      return TDCR_EINVAL;
    default: /* GSL_EDOM (singular), GSL_ESING, GSL_EMAXITER, ... */
      return TDCR_ENUMERIC;
  }
}

/* Write a printf-style message to d->errmsg and return s. */
#if defined(__GNUC__)
__attribute__((format(printf, 3, 4)))
#endif
static tdcr_status
stiffness_fail(tdcr_data* d, tdcr_status s, const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(d->errmsg, sizeof d->errmsg, fmt, ap);
  va_end(ap);
  return s;
}

/* ------------------------------------------------------------ work */

tdcr_compliance_work* tdcr_compliance_work_create(const tdcr_robot* r) {
  if (!r || r->n_disk < 1) return NULL;
  tdcr_compliance_work* w = calloc(1, sizeof *w);
  if (!w) return NULL;
  int n_lock = r->n_lock > 0 ? r->n_lock : 1;
  size_t n = (size_t)(3 * r->n_disk + 3 * (n_lock - 1));
  w->robot = r;
  w->n_max = (int)n;
  w->J = malloc(n * n * sizeof(double));
  w->B = malloc(n * 6 * sizeof(double));
  w->J0 = malloc(n * n * sizeof(double));
  w->B0 = malloc(n * 6 * sizeof(double));
  w->P = malloc(n * 6 * sizeof(double));
  w->x = malloc(n * sizeof(double));
  w->perm = malloc(n * sizeof(int));
  w->pos = malloc(3 * (size_t)(r->n_disk + 1) * sizeof(double));
  w->state = tdcr_state_create(r);
  if (!w->J || !w->B || !w->J0 || !w->B0 || !w->P || !w->x || !w->perm || !w->pos || !w->state)
    goto fail;
  return w;
fail:
  tdcr_compliance_work_destroy(w);
  return NULL;
}

void tdcr_compliance_work_destroy(tdcr_compliance_work* w) {
  if (!w) return;
  tdcr_state_destroy(w->state);
  free(w->pos);
  free(w->perm);
  free(w->x);
  free(w->P);
  free(w->B0);
  free(w->J0);
  free(w->B);
  free(w->J);
  free(w);
}

static tdcr_status check_args(const tdcr_robot* r, tdcr_data* d, const tdcr_compliance_work* w) {
  if (d->robot != r || w->robot != r)
    return stiffness_fail(d, TDCR_EINVAL, "compliance: data or work made from another robot");
  if (!d->has_equilibrium || !d->converged)
    return stiffness_fail(d, TDCR_EINVAL, "compliance: the data holds no converged equilibrium");
  if (tdcr_n_unknown(r, d) > w->n_max)
    return stiffness_fail(d, TDCR_EINVAL, "compliance: %d unknowns exceed the work's %d",
                          tdcr_n_unknown(r, d), w->n_max);
  return TDCR_OK;
}

/* ------------------------------------------------------------ analytic */

/* Multiply every entry of the n x m matrix A by 1 + rel s, s = +-1 in a
 * fixed pattern (a hash of the index): the deterministic rounding probe of
 * tdcr_compliance_floor. */
static void probe(double* A, size_t n, double rel) {
  for (size_t i = 0; i < n; i++) A[i] *= 1.0 + (((i * 2654435761u) >> 7) & 1u ? rel : -rel);
}

/* J, B and P at d's equilibrium into w (the analytic J: a forward-
 * difference one limits C to ~5e-6 relative). */
static tdcr_status linearize(const tdcr_robot* r, tdcr_data* d, tdcr_compliance_work* w) {
  tdcr_status st = check_args(r, d, w);
  if (st) return st;
  tdcr_jacobian_kind kind = d->opts.jacobian;
  d->opts.jacobian = TDCR_JAC_ANALYTIC;
  st = tdcr_linearize(r, d, r->n_disk, w->J, w->B, w->P);
  d->opts.jacobian = kind;
  return st;
}

/* C = -P J^-1 B from w's J (factored in place), B and P; with rel > 0, J
 * and B are first perturbed by probe(rel). */
static tdcr_status solve_c(tdcr_data* d, tdcr_compliance_work* w, int N, double rel, double C[36]) {
  if (rel > 0.0) {
    probe(w->J, (size_t)N * (size_t)N, rel);
    probe(w->B, (size_t)N * 6, rel);
  }
  /* a singular J means the equilibrium is not isolated: it has no compliance */
  if (tdcr_lu_factor(w->J, N, w->perm) != 0)
    return stiffness_fail(d, TDCR_ENUMERIC, "compliance: J is singular or not finite");
  for (int c = 0; c < 6; c++) {
    for (int i = 0; i < N; i++) w->x[i] = w->B[6 * i + c];
    tdcr_lu_solve(w->J, N, w->perm, w->x);
    for (int i = 0; i < 6; i++) {
      double s = 0.0;
      for (int k = 0; k < N; k++) s += w->P[i * N + k] * w->x[k];
      C[6 * i + c] = -s;
      if (!isfinite(C[6 * i + c]))
        return stiffness_fail(d, TDCR_ENUMERIC, "compliance: C[%d][%d] is not finite", i, c);
    }
  }
  return TDCR_OK;
}

/* The floor's rounding probe: n eps relative, n the unknown count */
static double probe_rel(int n) {
  return (double)n * DBL_EPSILON;
}

tdcr_status tdcr_compliance(const tdcr_robot* r, tdcr_data* d, tdcr_compliance_work* w,
                            double C[36]) {
  tdcr_status st = linearize(r, d, w);
  return st ? st : solve_c(d, w, tdcr_n_unknown(r, d), 0.0, C);
}

tdcr_status tdcr_compliance_floor(const tdcr_robot* r, tdcr_data* d, tdcr_compliance_work* w,
                                  const double C[36], double dC[36]) {
  double Cp[36];
  int n = tdcr_n_unknown(r, d);
  tdcr_status st = linearize(r, d, w);
  if (st == TDCR_OK) st = solve_c(d, w, n, probe_rel(n), Cp);
  if (st) return st;
  for (int i = 0; i < 36; i++) dC[i] = Cp[i] - C[i];
  return TDCR_OK;
}

/* tdcr_compliance and tdcr_compliance_floor on one linearisation (the
 * same J, B and P either way: the results are those of the two calls) */
tdcr_status stiffness_compliance_and_floor(const tdcr_robot* r, tdcr_data* d,
                                           tdcr_compliance_work* w, double C[36], double dC[36]) {
  int n = tdcr_n_unknown(r, d);
  tdcr_status st = linearize(r, d, w);
  if (st) return st;
  memcpy(w->J0, w->J, (size_t)n * (size_t)n * sizeof(double));
  memcpy(w->B0, w->B, (size_t)n * 6 * sizeof(double));
  if ((st = solve_c(d, w, n, 0.0, C))) return st;
  memcpy(w->J, w->J0, (size_t)n * (size_t)n * sizeof(double));
  memcpy(w->B, w->B0, (size_t)n * 6 * sizeof(double));
  double Cp[36];
  if ((st = solve_c(d, w, n, probe_rel(n), Cp))) return st;
  for (int i = 0; i < 36; i++) dC[i] = Cp[i] - C[i];
  return TDCR_OK;
}

/* ------------------------------------------------------------ finite differences */

void tdcr_fd_opts_default(tdcr_fd_opts* o) {
  o->h_force = 0.0;
  o->h_moment = 0.0;
  o->tol_residual = 0.0;
}

/* The results of d's last solve, which the re-solves overwrite. */
typedef struct solve_results {
  int converged, iterations, n_eval;
  double residual, constraint_residual;
  tdcr_solve_opts opts;
} solve_results;

static void results_save(const tdcr_data* d, solve_results* s) {
  s->converged = d->converged;
  s->iterations = d->iterations;
  s->n_eval = d->n_eval;
  s->residual = d->residual;
  s->constraint_residual = d->constraint_residual;
  s->opts = d->opts;
}

static void results_restore(tdcr_data* d, const solve_results* s) {
  d->converged = s->converged;
  d->iterations = s->iterations;
  d->n_eval = s->n_eval;
  d->residual = s->residual;
  d->constraint_residual = s->constraint_residual;
  d->opts = s->opts;
}

/* The step that reproduces d's scene, with a free load slot on the tip
 * disk; *slot gets its index. */
static tdcr_status scene_step(const tdcr_robot* r, tdcr_data* d, tdcr_step* s, int* slot) {
  memset(s, 0, sizeof *s);
  if (d->n_engaged < 1)
    return stiffness_fail(d, TDCR_EINVAL, "compliance_fd: no lock engaged (a step needs one)");
  if (d->n_load > TDCR_MAX_STEP_LOADS)
    return stiffness_fail(d, TDCR_EINVAL, "compliance_fd: %d loads exceed a step's %d", d->n_load,
                          TDCR_MAX_STEP_LOADS);
  s->n_lock = d->n_engaged;
  memcpy(s->lock, d->engaged, (size_t)d->n_engaged * sizeof(int));
  for (int k = 0; k < r->n_tendon; k++) s->tension[k] = fmax(0.0, d->tension[k] - r->pretension);
  memcpy(s->gravity, d->gravity, sizeof s->gravity);
  s->n_load = d->n_load;
  memcpy(s->load, d->load, (size_t)d->n_load * sizeof(tdcr_load));
  *slot = -1;
  for (int l = 0; l < s->n_load; l++)
    if (s->load[l].disk == r->n_disk) *slot = l;
  if (*slot < 0) {
    if (s->n_load == TDCR_MAX_STEP_LOADS)
      return stiffness_fail(d, TDCR_EINVAL, "compliance_fd: no room for a tip load");
    *slot = s->n_load++;
    memset(&s->load[*slot], 0, sizeof(tdcr_load));
    s->load[*slot].disk = r->n_disk;
  }
  return TDCR_OK;
}

/* Solve the scene with the tip load slot set to base + dh e_c; read the
 * tip pose; restore d's equilibrium. */
static tdcr_status perturbed_pose(const tdcr_robot* r, tdcr_data* d, tdcr_compliance_work* w,
                                  tdcr_step* s, int slot, const tdcr_load* base, int c, double dh,
                                  double pos[3], double R[9]) {
  s->load[slot] = *base;
  if (c < 3)
    s->load[slot].force[c] += dh;
  else
    s->load[slot].moment[c - 3] += dh;
  tdcr_status st = tdcr_solve_step(r, d, s);
  if (st == TDCR_OK) {
    memcpy(pos, d->pos + 3 * r->n_disk, 3 * sizeof(double));
    memcpy(R, d->rot + 9 * r->n_disk, 9 * sizeof(double));
  }
  tdcr_state_restore(r, d, w->state);
  return st;
}

tdcr_status tdcr_compliance_fd(const tdcr_robot* r, tdcr_data* d, tdcr_compliance_work* w,
                               const tdcr_fd_opts* o, double C[36]) {
  tdcr_status st = check_args(r, d, w);
  if (st) return st;
  tdcr_fd_opts opt;
  if (o)
    opt = *o;
  else
    tdcr_fd_opts_default(&opt);
  double ei = r->EI_c + r->n_backbone * r->EI_b, l = r->length;
  double hf = opt.h_force > 0.0 ? opt.h_force : 1e-4 * ei / (l * l);
  double hm = opt.h_moment > 0.0 ? opt.h_moment : 1e-4 * ei / l;
  double tol = opt.tol_residual > 0.0 ? opt.tol_residual : 1e-12 * ei / l;

  tdcr_step s;
  int slot;
  st = scene_step(r, d, &s, &slot);
  if (st) return st;
  tdcr_load base = s.load[slot];
  solve_results saved;
  results_save(d, &saved);
  tdcr_state_save(d, w->state);
  d->opts.tol_residual = tol;

  for (int c = 0; c < 6 && st == TDCR_OK; c++) {
    double h = c < 3 ? hf : hm, pp[3], Rp[9], pm[3], Rm[9];
    st = perturbed_pose(r, d, w, &s, slot, &base, c, h, pp, Rp);
    if (st == TDCR_OK) st = perturbed_pose(r, d, w, &s, slot, &base, c, -h, pm, Rm);
    if (st) break;
    double D[9], rv[3];
    for (int i = 0; i < 3; i++)
      for (int k = 0; k < 3; k++) {
        D[3 * i + k] = 0.0;
        for (int m = 0; m < 3; m++) D[3 * i + k] += Rp[3 * i + m] * Rm[3 * k + m];
      }
    tdcr_rot_log(rv, D);
    for (int i = 0; i < 3; i++) {
      C[6 * i + c] = (pp[i] - pm[i]) / (2.0 * h);
      C[6 * (3 + i) + c] = rv[i] / (2.0 * h);
    }
  }
  char msg[sizeof d->errmsg];
  memcpy(msg, d->errmsg, sizeof msg);
  results_restore(d, &saved);
  if (st) {
    snprintf(d->errmsg, sizeof d->errmsg, "compliance_fd: re-solve: %.400s", msg);
    return st;
  }
  return TDCR_OK;
}
