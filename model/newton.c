/* newton.c: the fast path of a solve, and the reduced models.
 *
 * A solve first runs Newton's method with the analytic Jacobian, one dense
 * LU factorisation (lu.c) per fresh Jacobian and a backtracking line search on the
 * residual's 2-norm; only if that fails does solve.c fall back to GSL's
 * hybridsj dogleg (robust, but it refactorises with Householder QR and
 * updates it by Broyden steps, which costs several times more on a warm
 * start) and then to continuation.
 *
 * Reduced models: the unknowns are x = S y and the equations W F(S y) = 0,
 * with S (N x M) and W (M x N) chosen from the scene:
 *  - planar, about the plane through z at angle alpha: one in-plane
 *    curvature per subsegment and one bending moment per locked portion;
 *    rows are the moments about the plane's normal and the portions'
 *    in-plane bending constraints (M = n + d);
 *  - full: S = W = I.
 * There is no separate twist-free model: out of a plane, the tendon pieces
 * have tangential components that load torsion, so twist is exactly zero
 * only in the planar scenes.
 * A reduced solution is accepted only if the FULL residual at x = S y meets
 * the tolerance, so it is an equilibrium of the full model, not an
 * approximation of one; otherwise solve.c solves the full model.
 */
#include <math.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "model_internal.h"
#include "tdcr_math.h"

static double inf_norm(const double* v, int n) {
  double m = 0.0;
  for (int i = 0; i < n; i++) {
    if (!isfinite(v[i])) return (double)INFINITY;
    if (fabs(v[i]) > m) m = fabs(v[i]);
  }
  return m;
}

static double sq_norm(const double* v, int n) {
  double s = 0.0;
  for (int i = 0; i < n; i++) s += v[i] * v[i];
  return s;
}

/* ------------------------------------------------------------ bases */

/* The planar model about the plane at angle alpha, as (index, value)
 * pairs: S (N x M) has at most two entries per column and W (M x N) two per
 * row, so applying them costs O(M). Returns M = n + n_portion. */
static void set_pair(int* idx, double* val, int c, int i0, double v0, int i1, double v1) {
  idx[2 * c] = i0;
  val[2 * c] = v0;
  idx[2 * c + 1] = i1;
  val[2 * c + 1] = v1;
}

static int build_planar_basis(const tdcr_robot* r, const tdcr_data* d, double alpha,
                              model_work* wk) {
  int n = r->n_disk;
  double ca = cos(alpha), sa = sin(alpha);
  for (int j = 0; j < n; j++) {
    /* curvature along (ca, sa); m_el is then EI kappa along the normal
       (-sa, ca), and so is every load moment of a planar scene */
    set_pair(wk->s_idx, wk->s_val, j, 3 * j, ca, 3 * j + 1, sa);
    set_pair(wk->w_idx, wk->w_val, j, 3 * j, -sa, 3 * j + 1, ca);
  }
  for (int p = 0; p < d->n_portion; p++) {
    int row = 3 * n + 3 * p, m = n + p;
    set_pair(wk->s_idx, wk->s_val, m, row, -sa, row + 1, ca); /* moment about the normal */
    set_pair(wk->w_idx, wk->w_val, m, row, ca, row + 1, sa);  /* bend along the plane */
  }
  return n + d->n_portion;
}

/* Plane of a planar scene, if there is one: the plane through z at the
 * angle of the tension resultant (or of the lateral load); gravity and load
 * forces lie in it, load moments are normal to it, the loaded tendons end on
 * one disk, and the current configuration and the portions' held bending lie
 * in it. The reduced solution is still checked on the full equations. */
int model_planar_scene(const tdcr_robot* r, const tdcr_data* d, double* alpha) {
  const model_work* wk = d->work;
  double rx = 0.0, ry = 0.0, tmax = 0.0;
  for (int k = 0; k < r->n_tendon; k++) {
    rx += d->tension[k] * wk->ct[k];
    ry += d->tension[k] * wk->st[k];
    tmax = fmax(tmax, d->tension[k]);
  }
  double lat[2] = {d->gravity[0], d->gravity[1]};
  for (int l = 0; l < d->n_load; l++) {
    lat[0] += d->load[l].force[0];
    lat[1] += d->load[l].force[1];
  }
  double a;
  if (hypot(rx, ry) > 1e-12 * (1.0 + tmax))
    a = atan2(ry, rx);
  else if (hypot(lat[0], lat[1]) > 1e-15)
    a = atan2(lat[1], lat[0]);
  else
    a = 0.0;
  double ca = cos(a), sa = sin(a), nx = -sa, ny = ca;
  /* forces in the plane, moments along its normal */
  if (fabs(d->gravity[0] * nx + d->gravity[1] * ny) > 1e-12 * (1.0 + fabs(d->gravity[2]))) return 0;
  for (int l = 0; l < d->n_load; l++) {
    const double* f = d->load[l].force;
    const double* m = d->load[l].moment;
    double fn = f[0] * nx + f[1] * ny, mag = fabs(f[0]) + fabs(f[1]) + fabs(f[2]);
    if (fabs(fn) > 1e-12 * (1e-12 + mag)) return 0;
    double mi = m[0] * ca + m[1] * sa, mm = fabs(m[0]) + fabs(m[1]) + fabs(m[2]);
    if (fabs(mi) > 1e-12 * (1e-12 + mm) || fabs(m[2]) > 1e-12 * (1e-12 + mm)) return 0;
  }
  /* Tendons need no mirror symmetry: every tendon's wrap angle at a disk is
     the subsegment's bend angle whatever its offset, so the capstan factors
     are common and the out-of-plane moments sum to r T_res sin(angle to the
     plane) = 0. That holds only while the loaded tendons end on one disk
     (else the resultant turns between segments). */
  int end = -1;
  for (int k = 0; k < r->n_tendon; k++) {
    if (d->tension[k] == 0.0) continue;
    if (end >= 0 && r->tendon_end[k] != end) return 0;
    end = r->tendon_end[k];
  }
  /* the starting configuration and the held portion values lie in the plane */
  for (int j = 0; j < r->n_disk; j++) {
    const double* k = d->q + 3 * j;
    if (fabs(-k[0] * sa + k[1] * ca) > 1e-12 || fabs(k[2]) > 1e-12) return 0;
  }
  for (int p = 0; p < d->n_portion; p++) {
    const double* t = d->portion[p].target;
    if (fabs(-t[0] * sa + t[1] * ca) > 1e-12 || fabs(t[2]) > 1e-12) return 0;
  }
  *alpha = a;
  return 1;
}

/* ------------------------------------------------------------ Newton */

/* 1 if x = S y to rounding, so that a residual at x is one at S y */
static int in_basis(const model_work* wk, int N, int M, const double* x, const double* y) {
  double* t = wk->xt;
  memset(t, 0, N * sizeof(double));
  for (int c = 0; c < M; c++)
    for (int k = 0; k < 2; k++) t[wk->s_idx[2 * c + k]] += wk->s_val[2 * c + k] * y[c];
  for (int i = 0; i < N; i++)
    if (fabs(t[i] - x[i]) > 1e-15 * (1.0 + fabs(x[i]))) return 0;
  return 1;
}

/* reduced residual g = W F(S y), full residual in wk->f */
static int eval(const tdcr_robot* r, tdcr_data* d, int full, int N, int M, const double* y,
                double* x, double* g) {
  model_work* wk = d->work;
  if (full) {
    memcpy(x, y, N * sizeof(double));
  } else {
    memset(x, 0, N * sizeof(double));
    for (int c = 0; c < M; c++)
      for (int k = 0; k < 2; k++) x[wk->s_idx[2 * c + k]] += wk->s_val[2 * c + k] * y[c];
  }
  int st = model_residual(r, d, x, wk->f);
  if (st) return st;
  if (full) {
    memcpy(g, wk->f, N * sizeof(double));
  } else {
    for (int m = 0; m < M; m++)
      g[m] = wk->w_val[2 * m] * wk->f[wk->w_idx[2 * m]] +
             wk->w_val[2 * m + 1] * wk->f[wk->w_idx[2 * m + 1]];
  }
  return GSL_SUCCESS;
}

/* reduced Jacobian W J S into wk->Jr (M x M). The planar model computes
 * only the columns J S (model_jacobian_planar): J S e_c sits in column
 * 3c for a subsegment, 3n + 3p for portion p. */
static int reduced_jacobian(const tdcr_robot* r, tdcr_data* d, int full, int N, int M,
                            const double* x, double alpha) {
  model_work* wk = d->work;
  double* J = full ? wk->Jr : wk->J;
  int n = r->n_disk, st;
  /* Newton evaluates the residual at x just before (the accepted trial is
     the last one evaluated), so the analytic Jacobian can reuse its state */
  if (d->opts.jacobian != TDCR_JAC_ANALYTIC)
    st = model_jacobian_fd(r, d, x, J);
  else if (full)
    st = model_jacobian_fresh(r, d, x, J);
  else
    st = model_jacobian_planar(r, d, x, alpha, J);
  wk->n_jac++;
  if (st || full) return st;
  for (int c = 0; c < M; c++) {
    int col = c < n ? 3 * c : 3 * n + 3 * (c - n);
    if (d->opts.jacobian != TDCR_JAC_ANALYTIC) { /* J S from the full Jacobian */
      for (int i = 0; i < N; i++)
        wk->xt[i] = wk->s_val[2 * c] * J[i * N + wk->s_idx[2 * c]] +
                    wk->s_val[2 * c + 1] * J[i * N + wk->s_idx[2 * c + 1]];
      for (int i = 0; i < N; i++) J[i * N + col] = wk->xt[i];
    }
    for (int m = 0; m < M; m++) /* Jr = W (J S) with the sparse W */
      wk->Jr[m * M + c] = wk->w_val[2 * m] * J[wk->w_idx[2 * m] * N + col] +
                          wk->w_val[2 * m + 1] * J[wk->w_idx[2 * m + 1] * N + col];
  }
  return GSL_SUCCESS;
}

/* z = H v, H the inverse of the last factorised Jacobian after Broyden's
 * rank-one updates: H_{k+1} v = H_k v + u_k (s_k . H_k v). */
static void apply_inverse(const model_work* wk, int M, const double* v, double* z) {
  memcpy(z, v, M * sizeof(double));
  tdcr_lu_solve(wk->Jr, M, wk->perm, z);
  for (int k = 0; k < wk->n_broyden; k++) {
    const double* u = wk->bro_u + (size_t)k * wk->n_max;
    const double* sk = wk->bro_s + (size_t)k * wk->n_max;
    double dot = 0.0;
    for (int i = 0; i < M; i++) dot += sk[i] * z[i];
    for (int i = 0; i < M; i++) z[i] += u[i] * dot;
  }
}

/* Broyden's good update of the inverse after an accepted step s = y - yprev
 * from g_prev to g: u = (s - H dg) / (s . H dg). It makes the chord steps
 * between refactorisations superlinear; the updates are kept with the LU
 * between solves (and in snapshots) and dropped when it is refreshed. With
 * dy = H g_prev from the step and z = H g, H dg = z - dy: one application
 * of the inverse serves both the update and the next step, which is
 * returned in dy (H_{k+1} g = z + u (s . z)). */
static void broyden_step(model_work* wk, int M) {
  double* z = wk->gprev;
  double* sk = wk->bro_s + (size_t)wk->n_broyden * wk->n_max;
  double* u = wk->bro_u + (size_t)wk->n_broyden * wk->n_max;
  apply_inverse(wk, M, wk->g, z);
  if (wk->n_broyden >= MODEL_BROYDEN_MAX) {
    memcpy(wk->dy, z, M * sizeof(double));
    return;
  }
  double den = 0.0, ss = 0.0, sz = 0.0;
  for (int i = 0; i < M; i++) {
    sk[i] = wk->y[i] - wk->yprev[i];
    u[i] = z[i] - wk->dy[i]; /* H dg for now */
    den += sk[i] * u[i];
    ss += sk[i] * sk[i];
    sz += sk[i] * z[i];
  }
  if (!(fabs(den) > 1e-12 * ss) || !isfinite(den)) { /* degenerate: no update */
    memcpy(wk->dy, z, M * sizeof(double));
    return;
  }
  for (int i = 0; i < M; i++) {
    u[i] = (sk[i] - u[i]) / den;
    wk->dy[i] = z[i] + u[i] * sz;
  }
  wk->n_broyden++;
}

/* Backtracking from y along -dy on |g|^2 (Armijo with c = 1e-4), at most
 * `tries` halvings. On acceptance y, g, xn, fa and *gg hold the new point,
 * which is also the last one evaluated (its frames serve the Jacobian). */
static int line_search(const tdcr_robot* r, tdcr_data* d, int full, int N, int M, int tries,
                       double* gg) {
  model_work* wk = d->work;
  double step = 1.0;
  for (int ls = 0; ls < tries; ls++, step *= 0.5) {
    for (int c = 0; c < M; c++) wk->yt[c] = wk->y[c] - step * wk->dy[c];
    if (eval(r, d, full, N, M, wk->yt, wk->xt, wk->gt)) continue;
    double ggt = sq_norm(wk->gt, M);
    if (ggt <= (1.0 - 1e-4 * step) * *gg) {
      memcpy(wk->y, wk->yt, M * sizeof(double));
      memcpy(wk->g, wk->gt, M * sizeof(double));
      memcpy(wk->xn, wk->xt, N * sizeof(double));
      memcpy(wk->fa, wk->f, N * sizeof(double));
      *gg = ggt;
      return 1;
    }
  }
  return 0;
}

/* identifies the system a cached LU belongs to: model kind, size and the
   locked portions */
static int lu_signature(const tdcr_data* d, tdcr_model_kind kind, int M) {
  unsigned h = 2166136261u;
  int v[3] = {(int)kind, M, d->n_portion};
  for (int i = 0; i < 3; i++) h = (h ^ (unsigned)v[i]) * 16777619u;
  for (int p = 0; p < d->n_portion; p++) {
    h = (h ^ (unsigned)d->portion[p].p) * 16777619u;
    h = (h ^ (unsigned)d->portion[p].q) * 16777619u;
  }
  const model_work* wk = d->work;
  if (wk->disp_mode) { /* and which tendons' tensions are unknowns */
    h = (h ^ 0x5a5au) * 16777619u;
    for (int i = 0; i < wk->n_active; i++) h = (h ^ (unsigned)wk->active[i]) * 16777619u;
  }
  return (int)(h & 0x7fffffff);
}

/* Accept the current point if it solves the full model (a reduced model's
 * solution must): x and *res get it. */
static int accept(const model_work* wk, int N, double tol, double* x, double* res) {
  *res = inf_norm(wk->fa, N);
  if (*res > tol) return 0;
  memcpy(x, wk->xn, N * sizeof(double));
  return 1;
}

int model_newton(const tdcr_robot* r, tdcr_data* d, tdcr_model_kind kind, double alpha, double* x,
                 const double* f0, double* res) {
  model_work* wk = d->work;
  int N = tdcr_n_unknown(r, d), full = kind == TDCR_MODEL_FULL;
  int M = full ? N : build_planar_basis(r, d, alpha, wk);
  double *y = wk->y, *g = wk->g, *dy = wk->dy;
  if (full)
    memcpy(y, x, N * sizeof(double));
  else
    for (int c = 0; c < M; c++) /* S has orthonormal columns: y = S^T x */
      y[c] =
          wk->s_val[2 * c] * x[wk->s_idx[2 * c]] + wk->s_val[2 * c + 1] * x[wk->s_idx[2 * c + 1]];
  if (f0 && (full || in_basis(wk, N, M, x, y))) { /* the caller's residual at x */
    memcpy(wk->xn, x, N * sizeof(double));
    memcpy(wk->f, f0, N * sizeof(double));
    if (full)
      memcpy(g, f0, N * sizeof(double));
    else
      for (int m = 0; m < M; m++)
        g[m] = wk->w_val[2 * m] * f0[wk->w_idx[2 * m]] +
               wk->w_val[2 * m + 1] * f0[wk->w_idx[2 * m + 1]];
  } else if (eval(r, d, full, N, M, y, wk->xn, g)) {
    return 0;
  }
  memcpy(wk->fa, wk->f, N * sizeof(double));
  double tol = d->opts.tol_residual, gg = sq_norm(g, M);
  /* a stricter stop where asked (solve.c: a solve from a guess), and the
     tolerance itself where that is not reached in max_iter */
  double tol_stop = wk->tol_scale > 0.0 ? tol * wk->tol_scale : tol;
  /* The LU of the last Jacobian is kept in the work between solves: a
     warm step reuses it (chord iterations) while the residual contracts
     tenfold per step, and refactorises otherwise. */
  int sig = lu_signature(d, kind, M);
  /* A planar LU of a nearby plane is kept too (the plane turns with the
     tension resultant when only some tensions change): the reduced
     Jacobian differs by O(dalpha), which the contraction test catches. */
  int fresh_needed = !(wk->lu_valid && wk->lu_sig == sig && fabs(alpha - wk->lu_alpha) < 0.1);
  int have_dy = 0; /* dy holds H g for the current g (from broyden_step) */
  for (int it = 0; it <= d->opts.max_iter; it++) {
    if (inf_norm(g, M) <= tol_stop) return accept(wk, N, tol, x, res);
    if (it == d->opts.max_iter) break;
    d->iterations++;
    int fresh = fresh_needed;
    if (fresh) {
      wk->lu_valid = 0;
      if (reduced_jacobian(r, d, full, N, M, wk->xn, alpha)) return 0;
      if (tdcr_lu_factor(wk->Jr, M, wk->perm)) return 0;
      wk->n_lu++;
      wk->n_broyden = 0;
      wk->lu_valid = 1;
      wk->lu_M = M;
      wk->lu_sig = sig;
      wk->lu_alpha = alpha;
      fresh_needed = 0;
    }
    if (fresh || !have_dy) apply_inverse(wk, M, g, dy);
    double gg0 = gg;
    memcpy(wk->yprev, y, M * sizeof(double));
    int accepted = line_search(r, d, full, N, M, fresh ? 12 : 1, &gg);
    if (!accepted && fresh) break;
    have_dy = 0;
    /* a stale factorisation must contract |g| by 10 per step, else refresh;
       after a rejected chord step the last evaluation was the trial, so the
       residual is evaluated again at the accepted point for the Jacobian */
    if (!accepted || gg > 0.01 * gg0) fresh_needed = 1;
    if (accepted && inf_norm(g, M) > tol_stop) { /* not done: update, and the next step */
      broyden_step(wk, M);
      have_dy = !fresh_needed;
    }
    if (!accepted) {
      if (eval(r, d, full, N, M, y, wk->xn, g)) return 0;
      memcpy(wk->fa, wk->f, N * sizeof(double));
    }
  }
  /* the stricter stop is a wish: a point within the tolerance itself is
     still a solution when the iterations end short of it */
  if (inf_norm(g, M) <= tol) return accept(wk, N, tol, x, res);
  *res = inf_norm(wk->fa, N);
  return 0;
}
