/* cosserat_rod.c: the rod between two disks.
 *
 * State along the arc s of one subsegment, in the frame of its base disk:
 * position p, frame R (rows), internal force n and moment m (what the part
 * beyond s exerts on the part before it; n is constant between disks, no
 * load acts there), and the constraint integrals c of a locked portion.
 * Kirchhoff rod (Rucker & Webster 2011 with v = e3):
 *   p' = R v,  R' = R [u]x,  n' = 0,  m' = -p' x n,  c' = c(u, v).
 * The strains (u, and v with shear/extension) solve the constitutive law
 *   h(u, v) = (R^T n, R^T m),
 *   h_m = E I(u) (u_x, u_y) + (0, 0, GJ u_z) + sum_c tau_c r_c x t_c + lambda_3 e_z,
 *   h_n = K_se (v - e_z) + sum_c tau_c t_c          (shear/extension only),
 * t_c = q_c / |q_c|, q_c = v + u x r_c the unit tangent of a cable at offset
 * r_c. E I(u) = EI_c + sum_b EI_b / (1 - r_bb (u_y cos psi_b - u_x sin psi_b))
 * is eq. (12) (the sliding passive backbones' offset curvature). Cables are
 * what runs beside the rod inside the cross-section's free body: continuous
 * tendons (then n, m are the total wrench of rod and tendons, Rucker &
 * Webster's formulation integrated once: no u' appears) and the passive
 * backbones of a locked portion, whose axial forces tau_b = a_b . lambda are
 * the multipliers' work. The density of the held values is
 *   c_i = sum_b a_bi |q_b| (i = 1, 2: the bending-angle vector the lengths
 *   imply, as the PCC model's), c_3 = u_z (twist),
 * so dh/dlambda = dc/d(u, v)^T: the multipliers are a Lagrangian's.
 *
 * The variational equations (forward sensitivities) are integrated with the
 * same RK4 stages as the state, in the state's own coordinates (dR as a
 * 3x3), so the Jacobian is the exact derivative of the discrete map, not of
 * the ODE only: a finite-difference check agrees to its truncation error.
 */
#include <math.h>
#include <string.h>

#include "cosserat_internal.h"
#include "tdcr_math.h"

typedef struct rhs_ctx {
  const cos_seg* sg;
  double n0[3];
  double lam[3];
  double xi[6];               /* warm start of the constitutive solve */
  double tprev[6], Hprev[36]; /* its last target and LU (chord predictor) */
  int pprev[6], have;
  int ncol;
  int fail;
} rhs_ctx;

static void cross(double r[3], const double a[3], const double b[3]) {
  double x = a[1] * b[2] - a[2] * b[1], y = a[2] * b[0] - a[0] * b[2],
         z = a[0] * b[1] - a[1] * b[0];
  r[0] = x;
  r[1] = y;
  r[2] = z;
}

/* h(xi), dh/dxi (d x d) and dh/dlambda (d x 3) */
static int eval_h(const cos_seg* sg, const double lam[3], const double* xi, double* h, double* H,
                  double* Hl) {
  int d = sg->ext ? 6 : 3, o = d - 3;
  double v[3] = {0.0, 0.0, 1.0};
  const double* u = xi + o;
  if (sg->ext) memcpy(v, xi, sizeof v);
  memset(h, 0, d * sizeof(double));
  memset(H, 0, d * d * sizeof(double));
  memset(Hl, 0, 3 * d * sizeof(double));
  double ei = sg->EI_c, g0 = 0.0, g1 = 0.0;
  if (sg->EI_b > 0.0)
    for (int b = 0; b < sg->n_bb; b++) {
      double den = 1.0 - sg->rb * (u[1] * sg->cb[b] - u[0] * sg->sb[b]);
      if (den < 0.05) return -1; /* bend radius at the backbone's pitch radius */
      double w = sg->EI_b / (den * den);
      ei += sg->EI_b / den;
      g0 -= w * sg->rb * sg->sb[b];
      g1 += w * sg->rb * sg->cb[b];
    }
  h[o] = ei * u[0];
  h[o + 1] = ei * u[1];
  h[o + 2] = sg->GJ * u[2];
  H[o * d + o] = ei + u[0] * g0;
  H[o * d + o + 1] = u[0] * g1;
  H[(o + 1) * d + o] = u[1] * g0;
  H[(o + 1) * d + o + 1] = ei + u[1] * g1;
  H[(o + 2) * d + o + 2] = sg->GJ;
  if (sg->ext)
    for (int i = 0; i < 3; i++) {
      h[i] = sg->Kse[i] * (v[i] - (i == 2 ? 1.0 : 0.0));
      H[i * d + i] = sg->Kse[i];
    }
  for (int k = 0; k < sg->n_cable; k++) {
    const cos_cable* c = sg->cable + k;
    double tau = c->tau + c->dtau[0] * lam[0] + c->dtau[1] * lam[1] + c->dtau[2] * lam[2];
    double q[3], t[3], rt[3];
    cross(q, u, c->r);
    for (int i = 0; i < 3; i++) q[i] += v[i];
    double nq = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    if (!(nq > 1e-6)) return -1;
    for (int i = 0; i < 3; i++) t[i] = q[i] / nq;
    cross(rt, c->r, t);
    /* P = (I - t t^T) / |q|; dt/dv = P, dt/du = -P [r]x; d(r x t) = [r]x dt.
       r = (rx, ry, 0) in the cross-section, so [r]x has five entries:
       rows of [r]x A: (ry A_2, -rx A_2, -ry A_0 + rx A_1); columns of
       A [r]x: (-ry A^2, rx A^2, ry A^0 - rx A^1) */
    double P[9], Pr[9], rP[9], rPr[9];
    for (int i = 0; i < 3; i++)
      for (int j = 0; j < 3; j++) P[3 * i + j] = ((i == j) - t[i] * t[j]) / nq;
    const double rx = c->r[0], ry = c->r[1];
    for (int i = 0; i < 3; i++) { /* Pr = -P [r]x */
      Pr[3 * i] = ry * P[3 * i + 2];
      Pr[3 * i + 1] = -rx * P[3 * i + 2];
      Pr[3 * i + 2] = -(ry * P[3 * i] - rx * P[3 * i + 1]);
    }
    for (int j = 0; j < 3; j++) { /* rP = [r]x P, rPr = [r]x Pr */
      rP[j] = ry * P[6 + j];
      rP[3 + j] = -rx * P[6 + j];
      rP[6 + j] = -ry * P[j] + rx * P[3 + j];
      rPr[j] = ry * Pr[6 + j];
      rPr[3 + j] = -rx * Pr[6 + j];
      rPr[6 + j] = -ry * Pr[j] + rx * Pr[3 + j];
    }
    for (int i = 0; i < 3; i++) {
      h[o + i] += tau * rt[i];
      for (int j = 0; j < 3; j++) H[(o + i) * d + o + j] += tau * rPr[3 * i + j];
      if (sg->ext) {
        h[i] += tau * t[i];
        for (int j = 0; j < 3; j++) {
          H[i * d + j] += tau * P[3 * i + j];
          H[i * d + o + j] += tau * Pr[3 * i + j];
          H[(o + i) * d + j] += tau * rP[3 * i + j];
        }
      }
      for (int a = 0; a < 3; a++) {
        Hl[(o + i) * 3 + a] += c->dtau[a] * rt[i];
        if (sg->ext) Hl[i * 3 + a] += c->dtau[a] * t[i];
      }
    }
  }
  if (sg->locked) {
    h[o + 2] += lam[2];
    Hl[(o + 2) * 3 + 2] += 1.0;
  }
  return 0;
}

/* c densities (3) and dc/dxi (3 x d) */
static void eval_c(const cos_seg* sg, const double* xi, double c[3], double* dc) {
  int d = sg->ext ? 6 : 3, o = d - 3;
  double v[3] = {0.0, 0.0, 1.0};
  const double* u = xi + o;
  if (sg->ext) memcpy(v, xi, sizeof v);
  memset(dc, 0, 3 * d * sizeof(double));
  c[0] = c[1] = 0.0;
  for (int b = 0; b < sg->n_bb; b++) {
    double r[3] = {sg->rb * sg->cb[b], sg->rb * sg->sb[b], 0.0}, q[3], t[3], rt[3];
    cross(q, u, r);
    for (int i = 0; i < 3; i++) q[i] += v[i];
    double nq = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2]);
    for (int i = 0; i < 3; i++) t[i] = q[i] / nq;
    cross(rt, r, t);
    for (int a = 0; a < 2; a++) {
      c[a] += sg->a[b][a] * nq;
      for (int i = 0; i < 3; i++) {
        dc[a * d + o + i] += sg->a[b][a] * rt[i];
        if (sg->ext) dc[a * d + i] += sg->a[b][a] * t[i];
      }
    }
  }
  c[2] = u[2];
  dc[2 * d + o + 2] = 1.0;
}

/* Solve H X = B for m columns of B (column c at B + 6 c) with the factors
 * of tdcr_lu_factor (rows swapped whole, as tdcr_lu_solve). */
static void lu_solve_cols(const double* LU, int d, const int* piv, double* B, int m) {
  double rd[6];
  for (int i = 0; i < d; i++) rd[i] = 1.0 / LU[i * d + i];
  for (int c = 0; c < m; c++) {
    double* b = B + 6 * c;
    for (int k = 0; k < d; k++) {
      int p = piv[k];
      if (p != k) {
        double t = b[k];
        b[k] = b[p];
        b[p] = t;
      }
    }
    for (int i = 1; i < d; i++) {
      double s = b[i];
      for (int j = 0; j < i; j++) s -= LU[i * d + j] * b[j];
      b[i] = s;
    }
    for (int i = d - 1; i >= 0; i--) {
      double s = b[i];
      for (int j = i + 1; j < d; j++) s -= LU[i * d + j] * b[j];
      b[i] = s * rd[i];
    }
  }
}

/* The strains at one point for the target (R^T n, R^T m): a chord step on
 * the last point's factorisation, then Newton until the step is below 1e-8
 * relative (quadratic convergence leaves ~1e-16 after it). H (LU, piv)
 * and Hl are those of the last Newton point, within 1e-8 of the solution. */
static int strains(rhs_ctx* cx, const double* tgt, double* H, int* piv, double* Hl) {
  const cos_seg* sg = cx->sg;
  int d = sg->ext ? 6 : 3;
  double h[6], dx[6];
  if (cx->have) {
    for (int i = 0; i < d; i++) dx[i] = tgt[i] - cx->tprev[i];
    tdcr_lu_solve(cx->Hprev, d, cx->pprev, dx);
    for (int i = 0; i < d; i++) cx->xi[i] += dx[i];
  }
  for (int it = 0; it < 40; it++) {
    if (eval_h(sg, cx->lam, cx->xi, h, H, Hl) || tdcr_lu_factor(H, d, piv)) return -1;
    double big = 0.0, sz = 0.0;
    for (int i = 0; i < d; i++) dx[i] = h[i] - tgt[i];
    tdcr_lu_solve(H, d, piv, dx);
    for (int i = 0; i < d; i++) {
      cx->xi[i] -= dx[i];
      big = fmax(big, fabs(dx[i]));
      sz = fmax(sz, fabs(cx->xi[i]));
    }
    if (!isfinite(big)) return -1;
    if (big <= 1e-8 * (1.0 + sz)) {
      memcpy(cx->tprev, tgt, d * sizeof(double));
      memcpy(cx->Hprev, H, d * d * sizeof(double));
      memcpy(cx->pprev, piv, d * sizeof(int));
      cx->have = 1;
      return 0;
    }
  }
  return -1;
}

static void rhs(rhs_ctx* cx, const double* y, double* dy) {
  const cos_seg* sg = cx->sg;
  int d = sg->ext ? 6 : 3, o = d - 3, piv[6];
  const double* R = y + 3;
  const double* m = y + 12;
  const double* n = cx->n0;
  double tgt[6], H[36], Hl[18], dcx[18], cd[3];
  if (sg->ext)
    for (int i = 0; i < 3; i++) tgt[i] = R[i] * n[0] + R[3 + i] * n[1] + R[6 + i] * n[2];
  for (int i = 0; i < 3; i++) tgt[o + i] = R[i] * m[0] + R[3 + i] * m[1] + R[6 + i] * m[2];
  if (strains(cx, tgt, H, piv, Hl)) {
    cx->fail = 1;
    memset(dy, 0, COS_NY * (1 + cx->ncol) * sizeof(double));
    return;
  }
  double v[3] = {0.0, 0.0, 1.0}, u[3], Rv[3];
  if (sg->ext) memcpy(v, cx->xi, sizeof v);
  memcpy(u, cx->xi + o, sizeof u);
  for (int i = 0; i < 3; i++) Rv[i] = R[3 * i] * v[0] + R[3 * i + 1] * v[1] + R[3 * i + 2] * v[2];
  memcpy(dy, Rv, sizeof Rv);
  /* R' = R [u]x: row i of R times the columns of [u]x */
  for (int i = 0; i < 3; i++) {
    const double* Ri = R + 3 * i;
    dy[3 + 3 * i + 0] = Ri[1] * u[2] - Ri[2] * u[1];
    dy[3 + 3 * i + 1] = Ri[2] * u[0] - Ri[0] * u[2];
    dy[3 + 3 * i + 2] = Ri[0] * u[1] - Ri[1] * u[0];
  }
  double t[3];
  cross(t, Rv, n);
  for (int i = 0; i < 3; i++) dy[12 + i] = -t[i];
  /* held values are integrated everywhere, so that a portion formed at
     this equilibrium can record them */
  eval_c(sg, cx->xi, cd, dcx);
  memcpy(dy + 15, cd, sizeof cd);
  /* the columns' strain variations: rv = dtarget - dh/dlambda dlambda,
     d xi = H^-1 rv, all columns in one substitution */
  double RV[6 * COS_NIN];
  for (int col = 0; col < cx->ncol; col++) {
    const double* Y = y + COS_NY * (col + 1);
    const double* dR = Y + 3;
    const double* dm = Y + 12;
    double* rv = RV + 6 * col;
    if (sg->ext) {
      for (int i = 0; i < 3; i++) rv[i] = dR[i] * n[0] + dR[3 + i] * n[1] + dR[6 + i] * n[2];
      if (col < 3)
        for (int i = 0; i < 3; i++) rv[i] += R[3 * col + i];
    }
    for (int i = 0; i < 3; i++)
      rv[o + i] = dR[i] * m[0] + dR[3 + i] * m[1] + dR[6 + i] * m[2] + R[i] * dm[0] +
                  R[3 + i] * dm[1] + R[6 + i] * dm[2];
    if (col >= 6)
      for (int i = 0; i < d; i++) rv[i] -= Hl[i * 3 + (col - 6)];
  }
  lu_solve_cols(H, d, piv, RV, cx->ncol);
  for (int col = 0; col < cx->ncol; col++) {
    const double* Y = y + COS_NY * (col + 1);
    double* dY = dy + COS_NY * (col + 1);
    const double* dR = Y + 3;
    const double* rv = RV + 6 * col;
    double dn[3] = {0.0, 0.0, 0.0};
    if (col < 3) dn[col] = 1.0;
    double dv[3] = {0.0, 0.0, 0.0}, du[3], dp[3];
    if (sg->ext) memcpy(dv, rv, sizeof dv);
    memcpy(du, rv + o, sizeof du);
    for (int i = 0; i < 3; i++)
      dp[i] = dR[3 * i] * v[0] + dR[3 * i + 1] * v[1] + dR[3 * i + 2] * v[2] + R[3 * i] * dv[0] +
              R[3 * i + 1] * dv[1] + R[3 * i + 2] * dv[2];
    memcpy(dY, dp, sizeof dp);
    for (int i = 0; i < 3; i++) {
      const double* Ri = R + 3 * i;
      const double* dRi = dR + 3 * i;
      dY[3 + 3 * i + 0] = dRi[1] * u[2] - dRi[2] * u[1] + Ri[1] * du[2] - Ri[2] * du[1];
      dY[3 + 3 * i + 1] = dRi[2] * u[0] - dRi[0] * u[2] + Ri[2] * du[0] - Ri[0] * du[2];
      dY[3 + 3 * i + 2] = dRi[0] * u[1] - dRi[1] * u[0] + Ri[0] * du[1] - Ri[1] * du[0];
    }
    double t1[3], t2[3];
    cross(t1, dp, n);
    cross(t2, Rv, dn);
    for (int i = 0; i < 3; i++) dY[12 + i] = -(t1[i] + t2[i]);
    for (int a = 0; a < 3; a++) { /* held values' derivatives: in a portion only */
      double s = 0.0;
      if (sg->locked)
        for (int i = 0; i < d; i++) s += dcx[a * d + i] * rv[i];
      dY[15 + a] = s;
    }
  }
}

int cos_seg_map(const cos_seg* sg, const double w[6], const double lam[3], int ncol, cos_map* mp) {
  enum { NMAX = COS_NY * (1 + COS_NIN) };
  double y[NMAX], k1[NMAX], k2[NMAX], k3[NMAX], k4[NMAX], yt[NMAX];
  int N = COS_NY * (1 + ncol);
  rhs_ctx cx;
  memset(&cx, 0, sizeof cx);
  cx.sg = sg;
  cx.ncol = ncol;
  memcpy(cx.n0, w, 3 * sizeof(double));
  memcpy(cx.lam, lam, 3 * sizeof(double));
  memset(y, 0, N * sizeof(double));
  y[3] = y[7] = y[11] = 1.0;
  memcpy(y + 12, w + 3, 3 * sizeof(double));
  for (int col = 3; col < 6 && col < ncol; col++) y[COS_NY * (col + 1) + 12 + (col - 3)] = 1.0;
  /* warm start of the strains: the linear law at the start */
  if (sg->ext) {
    for (int i = 0; i < 3; i++) cx.xi[i] = (i == 2 ? 1.0 : 0.0) + w[i] / sg->Kse[i];
    cx.xi[3] = w[3] / sg->EI_c;
    cx.xi[4] = w[4] / sg->EI_c;
    cx.xi[5] = w[5] / sg->GJ;
  } else {
    cx.xi[0] = w[3] / sg->EI_c;
    cx.xi[1] = w[4] / sg->EI_c;
    cx.xi[2] = w[5] / sg->GJ;
  }
  double h = sg->l / sg->n_step;
  for (int s = 0; s < sg->n_step; s++) {
    rhs(&cx, y, k1);
    for (int i = 0; i < N; i++) yt[i] = y[i] + 0.5 * h * k1[i];
    rhs(&cx, yt, k2);
    for (int i = 0; i < N; i++) yt[i] = y[i] + 0.5 * h * k2[i];
    rhs(&cx, yt, k3);
    for (int i = 0; i < N; i++) yt[i] = y[i] + h * k3[i];
    rhs(&cx, yt, k4);
    for (int i = 0; i < N; i++) y[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    if (cx.fail) return -1;
  }
  for (int i = 0; i < N; i++)
    if (!isfinite(y[i])) return -1;
  /* outputs: p, R, n, m, c */
  memcpy(mp->o, y, 12 * sizeof(double));
  memcpy(mp->o + 12, w, 3 * sizeof(double));
  memcpy(mp->o + 15, y + 12, 6 * sizeof(double));
  memset(mp->J, 0, sizeof mp->J);
  for (int col = 0; col < ncol; col++) {
    const double* Y = y + COS_NY * (col + 1);
    for (int i = 0; i < 12; i++) mp->J[i * COS_NIN + col] = Y[i];
    if (col < 3) mp->J[(12 + col) * COS_NIN + col] = 1.0;
    for (int i = 0; i < 6; i++) mp->J[(15 + i) * COS_NIN + col] = Y[12 + i];
  }
  return 0;
}
