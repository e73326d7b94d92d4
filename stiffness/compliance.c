/* compliance.c: the tip compliance matrix of an equilibrium.
 *
 * Analytic path: at an equilibrium F(x, w) = 0 (x = curvatures and internal
 * moments, w = tip wrench), a small wrench dw moves the unknowns by
 * dx = -J^-1 B dw (J = dF/dx, B = dF/dw), and the tip pose by P dx, so
 * C = -P J^-1 B. J, B, P come from tdcr_linearize; J is factorised once (LU
 * with partial pivoting, in this file: lu_decomp/lu_solve) and solved for
 * the six columns of B. Tensions, friction directions and the portions'
 * recorded values are part of F and stay fixed, as CONVENTIONS.md asks.
 *
 * Finite-difference path (tests): central differences of equilibria
 * re-solved with +-h of each wrench component added as a load on the tip
 * disk. Its error is O(h^2) (curvature of the load-displacement map) plus
 * the solver's residual tolerance times the compliance, divided by h.
 *
 * Invariant: all memory of this module is allocated in
 * tdcr_compliance_work_create; tdcr_compliance, the model's tdcr_linearize
 * and the CMI's Jacobi SVD allocate nothing. The LU is our own (about 30
 * lines) because GSL 2.7's gsl_linalg_LU_decomp allocates and frees a pivot
 * vector on every call (3 mallocs, measured); with N ~ 50-100 unknowns the
 * O(N^3/3) loop is small next to tdcr_linearize, and it skips zero entries
 * of the sparse J.
 */
#define _POSIX_C_SOURCE 200809L

#include <float.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <gsl/gsl_errno.h>

#include "stiffness_internal.h"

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

tdcr_status stiffness_fail(tdcr_data* d, tdcr_status s, const char* fmt, ...) {
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(d->errmsg, sizeof d->errmsg, fmt, ap);
  va_end(ap);
  return s;
}

tdcr_status stiffness_errf(char* err, size_t err_sz, tdcr_status s, const char* fmt, ...) {
  if (err && err_sz) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err, err_sz, fmt, ap);
    va_end(ap);
  }
  return s;
}

double stiffness_now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void stiffness_rot_log(double w[3], const double R[9]) {
  double v[3] = {0.5 * (R[7] - R[5]), 0.5 * (R[2] - R[6]), 0.5 * (R[3] - R[1])};
  double s = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  double c = 0.5 * (R[0] + R[4] + R[8] - 1.0);
  double th = atan2(s, c);
  if (c > -0.9) {
    /* theta / sin(theta), with its series below 1e-4 rad */
    double f = s < 1e-4 ? 1.0 + th * th / 6.0 : th / s;
    for (int i = 0; i < 3; i++) w[i] = f * v[i];
    return;
  }
  /* near pi the skew part vanishes: take the axis from the symmetric part
   * R + R^T = 2 cos(th) I + 2 (1 - cos(th)) a a^T, sign from the skew part */
  int k = 0;
  for (int i = 1; i < 3; i++)
    if (R[4 * i] > R[4 * k]) k = i;
  double a[3];
  for (int i = 0; i < 3; i++) a[i] = 0.5 * (R[3 * i + k] + R[3 * k + i]) - (i == k ? c : 0.0);
  double nrm = sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  double sg = (a[0] * v[0] + a[1] * v[1] + a[2] * v[2]) < 0.0 ? -1.0 : 1.0;
  for (int i = 0; i < 3; i++) w[i] = sg * th * a[i] / nrm;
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
  w->P = malloc(n * 6 * sizeof(double));
  w->x = malloc(n * sizeof(double));
  w->perm = malloc(n * sizeof(size_t));
  w->pos = malloc(3 * (size_t)(r->n_disk + 1) * sizeof(double));
  w->state = tdcr_state_create(r);
  if (!w->J || !w->B || !w->P || !w->x || !w->perm || !w->pos || !w->state) goto fail;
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

/* In-place LU with partial pivoting of the row-major n x n matrix A:
 * P A = L U, L unit lower (below the diagonal), U upper; row k was swapped
 * with row perm[k] >= k at elimination step k. Returns the first step whose
 * pivot column is all zero (or not finite), or -1: a singular J means the
 * equilibrium is not isolated and has no compliance. */
static int lu_decomp(double* A, size_t* perm, int n) {
  for (int k = 0; k < n; k++) {
    int p = k;
    double big = fabs(A[k * n + k]);
    for (int i = k + 1; i < n; i++) {
      double a = fabs(A[i * n + k]);
      if (a > big) {
        big = a;
        p = i;
      }
    }
    if (!(big > 0.0) || !isfinite(big)) return k;
    perm[k] = (size_t)p;
    if (p != k) {
      for (int j = 0; j < n; j++) {
        double t = A[k * n + j];
        A[k * n + j] = A[p * n + j];
        A[p * n + j] = t;
      }
    }
    double inv = 1.0 / A[k * n + k];
    for (int i = k + 1; i < n; i++) {
      double l = A[i * n + k] * inv;
      A[i * n + k] = l;
      if (l == 0.0) continue; /* sparse J: most rows below the pivot are zero */
      for (int j = k + 1; j < n; j++) A[i * n + j] -= l * A[k * n + j];
    }
  }
  return -1;
}

/* Solve A x = b with the factors of lu_decomp; b has stride bs. */
static void lu_solve(const double* A, const size_t* perm, int n, const double* b, size_t bs,
                     double* x) {
  for (int i = 0; i < n; i++) x[i] = b[(size_t)i * bs];
  for (int k = 0; k < n; k++) {
    size_t p = perm[k];
    if (p != (size_t)k) {
      double t = x[k];
      x[k] = x[p];
      x[p] = t;
    }
  }
  for (int i = 1; i < n; i++) {
    double s = x[i];
    for (int j = 0; j < i; j++) s -= A[i * n + j] * x[j];
    x[i] = s;
  }
  for (int i = n - 1; i >= 0; i--) {
    double s = x[i];
    for (int j = i + 1; j < n; j++) s -= A[i * n + j] * x[j];
    x[i] = s / A[i * n + i];
  }
}

/* Multiply every entry of the n x m matrix A by 1 + rel s, s = +-1 in a
 * fixed pattern (a hash of the index): the deterministic rounding probe of
 * tdcr_compliance_floor. */
static void probe(double* A, size_t n, double rel) {
  for (size_t i = 0; i < n; i++) A[i] *= 1.0 + (((i * 2654435761u) >> 7) & 1u ? rel : -rel);
}

/* C = -P J^-1 B at d's equilibrium; with rel > 0, J and B are first
 * perturbed by probe(rel). */
static tdcr_status compliance_at(const tdcr_robot* r, tdcr_data* d, tdcr_compliance_work* w,
                                 double rel, double C[36]) {
  tdcr_status st = check_args(r, d, w);
  if (st) return st;
  int N = tdcr_n_unknown(r, d);
  /* the analytic J: a forward-difference one limits C to ~5e-6 relative */
  tdcr_jacobian_kind kind = d->opts.jacobian;
  d->opts.jacobian = TDCR_JAC_ANALYTIC;
  st = tdcr_linearize(r, d, r->n_disk, w->J, w->B, w->P);
  d->opts.jacobian = kind;
  if (st) return st;
  if (rel > 0.0) {
    probe(w->J, (size_t)N * (size_t)N, rel);
    probe(w->B, (size_t)N * 6, rel);
  }
  int sing = lu_decomp(w->J, w->perm, N);
  if (sing >= 0)
    return stiffness_fail(d, TDCR_ENUMERIC, "compliance: J is singular (pivot %d)", sing);
  for (int c = 0; c < 6; c++) {
    lu_solve(w->J, w->perm, N, w->B + c, 6, w->x);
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

tdcr_status tdcr_compliance(const tdcr_robot* r, tdcr_data* d, tdcr_compliance_work* w,
                            double C[36]) {
  return compliance_at(r, d, w, 0.0, C);
}

tdcr_status tdcr_compliance_floor(const tdcr_robot* r, tdcr_data* d, tdcr_compliance_work* w,
                                  const double C[36], double dC[36]) {
  double Cp[36];
  int n = tdcr_n_unknown(r, d);
  tdcr_status st = compliance_at(r, d, w, (double)n * DBL_EPSILON, Cp);
  if (st) return st;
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
    stiffness_rot_log(rv, D);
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
