/* jacobian.c: the analytic Jacobian of the residual of statics.c.
 *
 * Changing the configuration q_c of subsegment c moves everything distal to
 * disk c-1 rigidly: a point X on disk i >= c moves by dX = v + w x (X - O_c),
 * with v = R_{c-1} dp and w = R_{c-1} dpsi from the subsegment's transform
 * (model_subsegment_diff). Only the tendon piece c (from disk c-1 to c)
 * changes direction non-rigidly, and only the wrap angles at disks c-1 and c
 * change, which scale the tensions of the pieces distal to them (capstan).
 * Hence, for the moment row of cut j (base of subsegment j):
 *  - j > c: the cut and every load beyond it move together; body-fixed
 *    tendon forces are unchanged in the cut's frame, world-fixed forces
 *    (weights, external loads) turn by -w in it, and tendon moments scale
 *    with the tension change;
 *  - j <= c: the cut is fixed; loads on disks >= c move with the rigid
 *    motion; piece c's two end forces cancel for j < c and not for j = c.
 * Every term is a cumulative sum from the tip, so the whole Jacobian costs
 * O(n^2) small vector operations, with no residual re-evaluation. The
 * locked-portion rows use the derivative of the Gauss-Legendre lengths (or
 * finite differences of the chord sum, which is local to one subsegment).
 * Checked against finite differences in tests/model/test_jacobian.c.
 */
#include <assert.h>
#include <math.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "model_internal.h"

/* per-disk record in jac_buf */
#define REC_FW 0  /* world-fixed force on disks >= c (3) */
#define REC_QA 3  /* sum [O_i]x [fw_i]x (9) */
#define REC_MP 12 /* pure moments (3) */
#define REC_T 15  /* per tendon: force (3), moment about origin (3) */

static int rec_size(const tdcr_robot* r) {
  return REC_T + 6 * r->n_tendon;
}

/* per-row maps of the distal rows, after the records (see distal_maps) */
static int dist_size(const tdcr_robot* r) {
  return 9 + 3 * r->n_tendon;
}

static double* dist_map(const tdcr_robot* r, const model_work* wk, int j) {
  return wk->jac_buf + (size_t)(r->n_disk + 2) * rec_size(r) + (size_t)j * dist_size(r);
}

size_t model_jac_buf_size(const tdcr_robot* r) {
  return (size_t)(r->n_disk + 2) * (rec_size(r) + dist_size(r));
}

static void skew(double S[9], const double a[3]) {
  S[0] = 0.0, S[1] = -a[2], S[2] = a[1];
  S[3] = a[2], S[4] = 0.0, S[5] = -a[0];
  S[6] = -a[1], S[7] = a[0], S[8] = 0.0;
}

/* cumulative sums from the tip, using what model_residual stored */
static void accumulate(const tdcr_robot* r, model_work* wk) {
  int n = r->n_disk, nt = r->n_tendon, rs = rec_size(r);
  double* B = wk->jac_buf;
  memset(B, 0, model_jac_buf_size(r) * sizeof(double));
  if (r->friction != 0.0) /* wrap-angle gradients at disks 1..e-1, once per Jacobian */
    for (int i = 1; i < n; i++)
      for (int k = 0; k < nt; k++)
        if (i < r->tendon_end[k])
          model_wrap_angle(wk->piece_u + 3 * (i * nt + k), wk->piece_u + 3 * ((i + 1) * nt + k),
                           wk->wrap_g + 6 * (i * nt + k), wk->wrap_g + 6 * (i * nt + k) + 3);
  for (int i = n; i >= 1; i--) {
    double* R = B + i * rs;
    const double* nx = B + (i + 1) * rs;
    const double* O = wk->pos + 3 * i;
    const double* f = wk->fw + 3 * i;
    double So[9], Sf[9], P[9];
    skew(So, O);
    skew(Sf, f);
    model_mat_mul(P, So, Sf);
    for (int c = 0; c < 3; c++) R[REC_FW + c] = nx[REC_FW + c] + f[c];
    for (int c = 0; c < 9; c++) R[REC_QA + c] = nx[REC_QA + c] + P[c];
    for (int c = 0; c < 3; c++) R[REC_MP + c] = nx[REC_MP + c] + wk->mp[3 * i + c];
    for (int k = 0; k < nt; k++) {
      double* t = R + REC_T + 6 * k;
      const double* tn = nx + REC_T + 6 * k;
      memcpy(t, tn, 6 * sizeof(double));
      int e = r->tendon_end[k];
      if (i > e) continue;
      const double* h = wk->hole + 3 * (i * nt + k);
      double fk[3], m[3];
      const double* u = wk->piece_u + 3 * (i * nt + k);
      double T = wk->piece_T[i * nt + k];
      for (int c = 0; c < 3; c++) fk[c] = -T * u[c];
      if (i < e) { /* pass-through: the in-plane part (statics.c) */
        const double* uo = wk->piece_u + 3 * ((i + 1) * nt + k);
        double To = wk->piece_T[(i + 1) * nt + k], nrm[3];
        model_disk_normal(nrm, wk->rot + 9 * i);
        double sn = model_pass_normal(T, u, To, uo, nrm);
        for (int c = 0; c < 3; c++) fk[c] += To * uo[c] - sn * nrm[c];
      }
      model_cross(m, h, fk);
      for (int c = 0; c < 3; c++) {
        t[c] += fk[c];
        t[3 + c] += m[c];
      }
    }
  }
}

/* What the tendons contribute to the columns of subsegment c for a rigid
 * motion (v, w) of everything beyond disk c-1. */
typedef struct tendon_terms {
  double Fb[3], M0b[3];           /* force and moment (about the origin) of the rigid
                                     pieces >= c+1 on disks >= c */
  double sF[3], sM[3];            /* the same weighted by each tendon's tension change */
  double W4[3];                   /* change of piece c's pull on disk c, about O_{c-1} */
  double Ac[3], Bc[3];            /* normal-force change at disk c beyond the rigid and
                                     tension-scaled part: moment about the origin, force */
  double Ap[3], Bp[3];            /* the same at disk c-1 (rows j < c only) */
  double dlnTp[TDCR_MAX_TENDONS]; /* d ln(tension) of the pieces beyond disk c */
} tendon_terms;

/* The wrap-angle changes at disks c-1 and c (pieces c-1 fixed, c moved by
 * du, c+1 rotated by w), as d ln T of piece c and of the pieces beyond. */
void model_tension_change(const tdcr_robot* r, const struct model_work* wk, int c, int k,
                          const double w[3], const double du[3], double* dlnTc, double* dlnTp) {
  int nt = r->n_tendon, e = r->tendon_end[k];
  double mu = r->friction * wk->fric_signed[k], dbm = 0.0, dbc = 0.0;
  if (mu != 0.0) {
    if (c >= 2) {
      const double* g = wk->wrap_g + 6 * ((c - 1) * nt + k);
      dbm = g[3] * du[0] + g[4] * du[1] + g[5] * du[2];
    }
    if (c < e) {
      const double* un = wk->piece_u + 3 * ((c + 1) * nt + k);
      const double* g = wk->wrap_g + 6 * (c * nt + k);
      double dun[3];
      model_cross(dun, w, un);
      dbc = g[0] * du[0] + g[1] * du[1] + g[2] * du[2] + g[3] * dun[0] + g[4] * dun[1] +
            g[5] * dun[2];
    }
  }
  *dlnTc = -mu * dbm;
  *dlnTp = -mu * (dbm + dbc);
}

/* The removed normal part -s n of the pass-through force (statics.c) at
 * disks c and c-1, where piece c's turn du changes s non-rigidly. At disk c
 * the records already turn -s n rigidly and scale it by dlnTp; what is left
 * is ds - dlnTp s = (dlnTc - dlnTp) T (1 - u.n) - T (du.n + u.(w x n)),
 * with u, T piece c's. At disk c-1 (fixed), ds = -dlnTc T (1 - u.n) + T du.n. */
static void pass_normal_change(const tdcr_robot* r, const model_work* wk, int c, int k,
                               const double w[3], const double du[3], double dlnTc,
                               tendon_terms* t) {
  int nt = r->n_tendon, e = r->tendon_end[k];
  const double* u = wk->piece_u + 3 * (c * nt + k);
  double T = wk->piece_T[c * nt + k], nrm[3], wn[3], m[3];
  if (c < e) {
    const double* h = wk->hole + 3 * (c * nt + k);
    model_disk_normal(nrm, wk->rot + 9 * c);
    model_cross(wn, w, nrm);
    double omu = 0.0, dun = 0.0, uwn = 0.0;
    for (int i = 0; i < 3; i++) {
      double di = u[i] - nrm[i];
      omu += 0.5 * di * di;
      dun += du[i] * nrm[i];
      uwn += u[i] * wn[i];
    }
    double ex = (dlnTc - t->dlnTp[k]) * T * omu - T * (dun + uwn), f[3];
    for (int i = 0; i < 3; i++) f[i] = -ex * nrm[i];
    model_cross(m, h, f);
    for (int i = 0; i < 3; i++) {
      t->Ac[i] += m[i];
      t->Bc[i] += f[i];
    }
  }
  if (c >= 2) { /* disk c-1 >= 1 is a pass-through disk since c <= e */
    const double* hp = wk->hole + 3 * ((c - 1) * nt + k);
    model_disk_normal(nrm, wk->rot + 9 * (c - 1));
    double omu = 0.0, dun = 0.0;
    for (int i = 0; i < 3; i++) {
      double di = u[i] - nrm[i];
      omu += 0.5 * di * di;
      dun += du[i] * nrm[i];
    }
    double ds = -dlnTc * T * omu + T * dun, f[3];
    for (int i = 0; i < 3; i++) f[i] = -ds * nrm[i];
    model_cross(m, hp, f);
    for (int i = 0; i < 3; i++) {
      t->Ap[i] += m[i];
      t->Bp[i] += f[i];
    }
  }
}

static void tendon_columns(const tdcr_robot* r, const model_work* wk, int c, const double w[3],
                           const double v[3], tendon_terms* t) {
  int nt = r->n_tendon;
  const double* Oc = wk->pos + 3 * c;
  const double* Ocm = wk->pos + 3 * (c - 1);
  const double* rec = wk->jac_buf + c * rec_size(r);
  memset(t, 0, sizeof *t);
  for (int k = 0; k < nt; k++) {
    if (c > r->tendon_end[k]) continue;
    const double* u = wk->piece_u + 3 * (c * nt + k);
    const double* h = wk->hole + 3 * (c * nt + k);
    double T = wk->piece_T[c * nt + k], L = wk->piece_len[c * nt + k];
    /* the hole on disk c moves rigidly; piece c turns about the hole on c-1 */
    double dh[3], rel[3] = {h[0] - Oc[0], h[1] - Oc[1], h[2] - Oc[2]}, du[3], dlnTc;
    model_cross(dh, w, rel);
    for (int i = 0; i < 3; i++) dh[i] += v[i];
    double ud = u[0] * dh[0] + u[1] * dh[1] + u[2] * dh[2];
    double iL = 1.0 / L;
    for (int i = 0; i < 3; i++) du[i] = (dh[i] - ud * u[i]) * iL;
    model_tension_change(r, wk, c, k, w, du, &dlnTc, &t->dlnTp[k]);
    /* pieces >= c+1 on disks >= c: all of tendon k on disks >= c, less
       piece c's pull on disk c (-T u at h) */
    const double* tr = rec + REC_T + 6 * k;
    double fb[3], m0b[3], hm[3];
    model_cross(hm, h, u);
    for (int i = 0; i < 3; i++) {
      fb[i] = tr[i] + T * u[i];
      m0b[i] = tr[3 + i] + T * hm[i];
      t->Fb[i] += fb[i];
      t->M0b[i] += m0b[i];
      t->sF[i] += t->dlnTp[k] * fb[i];
      t->sM[i] += t->dlnTp[k] * m0b[i];
    }
    pass_normal_change(r, wk, c, k, w, du, dlnTc, t);
    /* piece c's pull on disk c, about O_{c-1}; its line passes the hole on c-1 */
    const double* hp = wk->hole + 3 * ((c - 1) * nt + k);
    double df[3], arm[3] = {hp[0] - Ocm[0], hp[1] - Ocm[1], hp[2] - Ocm[2]}, mm[3];
    for (int i = 0; i < 3; i++) df[i] = -(dlnTc * T * u[i] + T * du[i]);
    model_cross(mm, arm, df);
    for (int i = 0; i < 3; i++) t->W4[i] += mm[i];
  }
}

/* Rows j <= c (fixed cuts): dM_j = A - O_{j-1} x Bv, plus W4 at j = c. */
static void rows_proximal(const model_work* wk, int c, const double w[3], const double v[3],
                          const tendon_terms* t, double* J, int N, int col, int rs) {
  const double* rec = wk->jac_buf + c * rs;
  const double* Oc = wk->pos + 3 * c;
  const double* Fw = rec + REC_FW;
  double A[3], Bv[3], t1[3], t2[3], t3[3], Mb[3], oxf[3], ocw[3], wxF[3];
  /* world-fixed loads on disks >= c: v x Fw + (Qb - [Fw]x [Oc]x) w, Qb = Qa^T */
  model_cross(t1, v, Fw);
  model_mat_tvec(t2, rec + REC_QA, w);
  model_cross(ocw, Oc, w);
  model_cross(t3, Fw, ocw);
  for (int i = 0; i < 3; i++) A[i] = t1[i] + t2[i] - t3[i];
  /* rigid tendon pieces: v x Fb + w x Mb + (Oc - O) x (w x Fb) */
  model_cross(t1, v, t->Fb);
  model_cross(oxf, Oc, t->Fb);
  for (int i = 0; i < 3; i++) Mb[i] = t->M0b[i] - oxf[i];
  model_cross(t2, w, Mb);
  model_cross(wxF, w, t->Fb);
  model_cross(t3, Oc, wxF);
  double Ap[3], Bp[3];
  for (int i = 0; i < 3; i++) {
    A[i] += t1[i] + t2[i] + t3[i] + t->sM[i] + t->Ac[i];
    Bv[i] = wxF[i] + t->sF[i] + t->Bc[i];
    Ap[i] = A[i] + t->Ap[i]; /* cuts j < c also carry disk c-1 */
    Bp[i] = Bv[i] + t->Bp[i];
  }
  for (int j = 1; j <= c; j++) {
    const double* O = wk->pos + 3 * (j - 1);
    const double* Aj = j < c ? Ap : A;
    double W[3], loc[3];
    model_cross(t1, O, j < c ? Bp : Bv);
    for (int i = 0; i < 3; i++) W[i] = Aj[i] - t1[i] + (j == c ? t->W4[i] : 0.0);
    model_mat_tvec(loc, wk->rot + 9 * (j - 1), W);
    for (int i = 0; i < 3; i++) J[(3 * (j - 1) + i) * N + col] = -loc[i];
  }
}

/* Rows j > c (cuts that move with the rigid motion): R^T (K_j w) - sum_k
 * dlnTp_k R^T L_{j,k}, K_j w = -Qa_j w + O_{j-1} x (Fw_j x w) + w x Mp_j,
 * L_{j,k} = (moment - O_{j-1} x force) of tendon k beyond the cut. Neither
 * depends on the column, so distal_maps forms R^T K_j (3 x 3) and
 * R^T L_{j,k} once per Jacobian, and each of the O(n^2) entries is one small
 * matrix-vector product. */
static void distal_maps(const tdcr_robot* r, const model_work* wk) {
  int rs = rec_size(r);
  for (int j = 2; j <= r->n_disk; j++) {
    const double* O = wk->pos + 3 * (j - 1);
    const double* R = wk->rot + 9 * (j - 1);
    const double* rj = wk->jac_buf + j * rs;
    const double* Fw = rj + REC_FW;
    const double* Mp = rj + REC_MP;
    double* D = dist_map(r, wk, j);
    double K[9];
    for (int a = 0; a < 3; a++) { /* column a of K_j: K_j e_a */
      double e[3] = {0.0, 0.0, 0.0}, fxw[3], t1[3], t2[3];
      e[a] = 1.0;
      model_cross(fxw, Fw, e);
      model_cross(t1, O, fxw);
      model_cross(t2, e, Mp);
      for (int i = 0; i < 3; i++) K[3 * i + a] = -rj[REC_QA + 3 * i + a] + t1[i] + t2[i];
    }
    for (int i = 0; i < 3; i++) /* R^T K */
      for (int a = 0; a < 3; a++)
        D[3 * i + a] = R[i] * K[a] + R[3 + i] * K[3 + a] + R[6 + i] * K[6 + a];
    for (int k = 0; k < r->n_tendon; k++) {
      const double* tr = rj + REC_T + 6 * k;
      double t3[3], L[3];
      model_cross(t3, O, tr);
      for (int i = 0; i < 3; i++) L[i] = tr[3 + i] - t3[i];
      model_mat_tvec(D + 9 + 3 * k, R, L);
    }
  }
}

static void rows_distal(const tdcr_robot* r, const model_work* wk, int c, const double w[3],
                        const tendon_terms* t, double* J, int N, int col) {
  for (int j = c + 1; j <= r->n_disk; j++) {
    const double* D = dist_map(r, wk, j);
    double loc[3];
    model_mat_vec(loc, D, w);
    for (int k = 0; k < r->n_tendon; k++) {
      if (t->dlnTp[k] == 0.0) continue;
      for (int i = 0; i < 3; i++) loc[i] -= t->dlnTp[k] * D[9 + 3 * k + i];
    }
    for (int i = 0; i < 3; i++) J[(3 * (j - 1) + i) * N + col] = loc[i];
  }
}

/* Column of subsegment c (1..n), component a, into J (N columns). */
static void column(const tdcr_robot* r, tdcr_data* d, int c, int a, const double* dpsi,
                   const double* dpp, double* J, int N) {
  model_work* wk = d->work;
  const double* Rc = wk->rot + 9 * (c - 1);
  double w[3], v[3];
  model_mat_vec(w, Rc, dpsi + 3 * a);
  model_mat_vec(v, Rc, dpp + 3 * a);
  tendon_terms t;
  tendon_columns(r, wk, c, w, v, &t);
  int col = 3 * (c - 1) + a, rs = rec_size(r);
  rows_proximal(wk, c, w, v, &t, J, N, col, rs);
  rows_distal(r, wk, c, w, &t, J, N, col);
}

/* Where the Jacobian's columns go. Full: column 3(c-1)+a for component a
 * of subsegment c, 3n+3p+b for M_int of portion p. Planar (newton.c's basis
 * S about the plane at angle alpha): only the columns J S, by linearity one
 * per subsegment, the combination ca d/dkx + sa d/dky stored at 3(c-1), and
 * one per portion, -sa d/dMx + ca d/dMy stored at 3n+3p; the other columns
 * are left untouched. */
typedef struct colmap {
  int planar;
  double ca, sa;
} colmap;

/* add the 3x3 block B (rows row.., components of a 3-vector unknown) to
 * the columns of that unknown starting at col, as the map says; dir is the
 * planar combination of the components */
static void put_block(const colmap* cm, double* J, int N, int row, int col, const double B[9],
                      const double dir[3]) {
  for (int i = 0; i < 3; i++) {
    if (cm->planar) {
      J[(row + i) * N + col] += dir[0] * B[3 * i] + dir[1] * B[3 * i + 1] + dir[2] * B[3 * i + 2];
      continue;
    }
    for (int a = 0; a < 3; a++) J[(row + i) * N + col + a] += B[3 * i + a];
  }
}

/* Eqs. (10) and (14) as printed, for subsegment c: the torsion GJ eps t
 * about the distal tangent t = Rs e_z and the internal moment Rs M_int turn
 * with the subsegment (dRs = [dpsi_a]x Rs). Corrects dm (which has the
 * base-cut torsion GJ eps e_z) and gives the M_int block, Rs. */
static void own_moment_paper(const tdcr_robot* r, const model_work* wk, int c, const double* x,
                             const double* dpsi, int p, double* dm, double* blk) {
  int n = r->n_disk;
  double Rs[9], t[3], eps = x[3 * (c - 1) + 2], rm[3] = {0.0, 0.0, 0.0}, d1[3], d2[3];
  model_subsegment_rotation(Rs, wk->rot + 9 * (c - 1), wk->rot + 9 * c);
  model_disk_normal(t, Rs);
  if (p >= 0) model_mat_vec(rm, Rs, x + 3 * n + 3 * p);
  dm[8] -= r->GJ;
  for (int i = 0; i < 3; i++) dm[3 * i + 2] += r->GJ * t[i];
  for (int a = 0; a < 3; a++) {
    model_cross(d1, dpsi + 3 * a, t);
    model_cross(d2, dpsi + 3 * a, rm);
    for (int i = 0; i < 3; i++) dm[3 * i + a] += r->GJ * eps * d1[i] + d2[i];
  }
  memcpy(blk, Rs, sizeof Rs);
}

typedef struct row_scale {
  double K[4], kt; /* N*m/rad on (c[0], c[1]) and on c[2] */
} row_scale;
static row_scale portion_scale(const tdcr_robot* r, double lp);

/* The linear map from the backbone lengths to the bending-angle vector:
 * c[0..1] = sum_b Lm[b], Lm[nb + b] times length b (model_portion_measure) */
static void measure_map(const tdcr_robot* r, double* Lm) {
  int nb = r->n_backbone;
  for (int b = 0; b < nb; b++) {
    double e[TDCR_MAX_BACKBONES] = {0}, cc[3];
    e[b] = 1.0;
    model_portion_measure(r, e, NULL, 0, 0, cc);
    Lm[b] = cc[0];
    Lm[nb + b] = cc[1];
  }
}

/* d c[0..1] / d k_a of one locked subsegment with curvatures k (the twist
 * row's derivative is l along epsilon): the derivative of the Gauss-Legendre
 * lengths, or central differences of the chord sum */
static void measure_block(const tdcr_robot* r, const tdcr_data* d, const double* Lm,
                          const double* k, double dc[2][3]) {
  int nb = r->n_backbone;
  double g[TDCR_MAX_BACKBONES][3], l = r->seg_length;
  for (int b = 0; b < nb; b++) {
    if (d->opts.length_method == TDCR_LENGTH_QUADRATURE) {
      model_backbone_length_diff(d, k, l, r->pitch_backbone, r->backbone_angle[b], g[b]);
      continue;
    }
    for (int a = 0; a < 3; a++) { /* chord sum: central differences, local */
      double kp[3] = {k[0], k[1], k[2]}, km[3] = {k[0], k[1], k[2]};
      double h = 1e-6 * (fabs(k[a]) > 1.0 ? fabs(k[a]) : 1.0);
      kp[a] += h;
      km[a] -= h;
      g[b][a] = (model_backbone_length(d, kp, l, r->pitch_backbone, r->backbone_angle[b]) -
                 model_backbone_length(d, km, l, r->pitch_backbone, r->backbone_angle[b])) /
                (2 * h);
    }
  }
  for (int a = 0; a < 3; a++) {
    dc[0][a] = dc[1][a] = 0.0;
    for (int b = 0; b < nb; b++) {
      dc[0][a] += Lm[b] * g[b][a];
      dc[1][a] += Lm[nb + b] * g[b][a];
    }
  }
}

static void constraint_rows(const tdcr_robot* r, tdcr_data* d, const double* x, double* J, int N,
                            const colmap* cm) {
  int n = r->n_disk;
  double Lm[2 * TDCR_MAX_BACKBONES], dir[3] = {cm->ca, cm->sa, 0.0};
  measure_map(r, Lm);
  double l = r->seg_length;
  for (int p = 0; p < d->n_portion; p++) {
    const tdcr_portion* po = d->portion + p;
    double lp = (po->q - po->p) * l;
    row_scale sc = portion_scale(r, lp);
    int row = 3 * n + 3 * p;
    for (int j = po->p + 1; j <= po->q; j++) {
      double B[9] = {0}, dc[2][3];
      measure_block(r, d, Lm, x + 3 * (j - 1), dc);
      for (int a = 0; a < 3; a++) {
        B[a] = sc.K[0] * dc[0][a] + sc.K[1] * dc[1][a];
        B[3 + a] = sc.K[2] * dc[0][a] + sc.K[3] * dc[1][a];
      }
      B[8] = l * sc.kt;
      put_block(cm, J, N, row, 3 * (j - 1), B, dir);
    }
    if (r->lock_model == TDCR_LOCK_ELASTIC) { /* rows - (M_y, -M_x, M_z) */
      static const double BM[9] = {0, -1, 0, 1, 0, 0, 0, 0, -1};
      double mdir[3] = {-cm->sa, cm->ca, 0.0};
      put_block(cm, J, N, row, 3 * n + 3 * p, BM, mdir);
    }
  }
}

/* the constraint rows' stiffness on (c - target): the row scaling of the
 * rigid form, the springs of the elastic one (lock_elastic.c) */
static row_scale portion_scale(const tdcr_robot* r, double lp) {
  row_scale sc;
  if (r->lock_model == TDCR_LOCK_ELASTIC) {
    model_lock_stiffness(r, lp, sc.K, &sc.kt);
    return sc;
  }
  double s = (r->EI_c + r->n_backbone * r->EI_b) / lp;
  sc.K[0] = sc.K[3] = s;
  sc.K[1] = sc.K[2] = 0.0;
  sc.kt = r->GJ / lp;
  return sc;
}

/* ------------------------------------------------ displacement rows */

/* The blocks of a displacement-driven solve (tendon_length.c): the residual
 * is linear in each base tension (every piece's tension is T c_i, the
 * capstan factors depend on the geometry only), so a tension column is the
 * moment rows of the tendon's loads at unit base tension; a length row
 * depends on subsegment c only through piece c (the pieces beyond move
 * rigidly with disk c-1's frame) and, with friction and EA, through the
 * capstan factors of the pieces from c on. */

/* The tension column of tendon k: minus its loads at unit base tension on
 * the moment rows (cumulative from its end disk; rows beyond it are 0). */
static void tension_column(const tdcr_robot* r, const model_work* wk, int k, double* J, int N,
                           int col) {
  int nt = r->n_tendon, e = r->tendon_end[k];
  double F[3] = {0.0, 0.0, 0.0}, M0[3] = {0.0, 0.0, 0.0};
  for (int j = e; j >= 1; j--) {
    const double* u_in = wk->piece_u + 3 * (j * nt + k);
    const double* h = wk->hole + 3 * (j * nt + k);
    double c_in = wk->piece_c[j * nt + k], f[3], m[3], t[3], loc[3];
    for (int c = 0; c < 3; c++) f[c] = -c_in * u_in[c];
    if (j < e) { /* pass-through: the in-plane part (statics.c) */
      const double* u_out = wk->piece_u + 3 * ((j + 1) * nt + k);
      double c_out = wk->piece_c[(j + 1) * nt + k], nrm[3];
      model_disk_normal(nrm, wk->rot + 9 * j);
      double sn = model_pass_normal(c_in, u_in, c_out, u_out, nrm);
      for (int c = 0; c < 3; c++) f[c] += c_out * u_out[c] - sn * nrm[c];
    }
    model_cross(m, h, f);
    for (int c = 0; c < 3; c++) {
      F[c] += f[c];
      M0[c] += m[c];
    }
    const double* O = wk->pos + 3 * (j - 1); /* cut j: about O_{j-1}, frame j-1 */
    model_cross(t, O, F);
    for (int c = 0; c < 3; c++) t[c] = M0[c] - t[c];
    model_mat_tvec(loc, wk->rot + 9 * (j - 1), t);
    for (int c = 0; c < 3; c++) J[(3 * (j - 1) + c) * N + col] = -loc[c];
  }
}

/* The displacement row of active tendon i (tendon k) into row `row`. */
static void length_row(const tdcr_robot* r, tdcr_data* d, const double* x, int k, int col_T,
                       double* J, int N, int row) {
  model_work* wk = d->work;
  int nt = r->n_tendon, e = r->tendon_end[k];
  double K = model_tendon_row_scale(r), ea = r->tendon_stiffness, T = d->tension[k];
  int elastic = ea > 0.0;
  double beyond = 0.0; /* sum_{j > c} c_j l_j, built from the end */
  if (elastic) {
    double cl = 0.0;
    for (int j = 1; j <= e; j++) cl += wk->piece_c[j * nt + k] * wk->piece_len[j * nt + k];
    J[row * N + col_T] = K * cl / ea;
  }
  for (int c = e; c >= 1; c--) {
    const double* Rc = wk->rot + 9 * (c - 1);
    const double* Oc = wk->pos + 3 * c;
    const double* h = wk->hole + 3 * (c * nt + k);
    const double* u = wk->piece_u + 3 * (c * nt + k);
    double lc = wk->piece_len[c * nt + k], cc = wk->piece_c[c * nt + k];
    double dpsi[9], dpp[9], rel[3] = {h[0] - Oc[0], h[1] - Oc[1], h[2] - Oc[2]};
    model_subsegment_diff(dpsi, dpp, x + 3 * (c - 1), r->seg_length);
    for (int a = 0; a < 3; a++) {
      double w[3], v[3], dh[3];
      model_mat_vec(w, Rc, dpsi + 3 * a);
      model_mat_vec(v, Rc, dpp + 3 * a);
      model_cross(dh, w, rel);
      for (int i = 0; i < 3; i++) dh[i] += v[i];
      double dl = u[0] * dh[0] + u[1] * dh[1] + u[2] * dh[2]; /* only piece c stretches */
      double val = -dl;
      if (elastic && T != 0.0) {
        double du[3], dlnTc = 0.0, dlnTp = 0.0;
        for (int i = 0; i < 3; i++) du[i] = (dh[i] - dl * u[i]) / lc;
        model_tension_change(r, wk, c, k, w, du, &dlnTc, &dlnTp);
        val += T / ea * (cc * dl + cc * lc * dlnTc + beyond * dlnTp);
      }
      J[row * N + 3 * (c - 1) + a] = K * val;
    }
    beyond += cc * lc;
  }
}

static void tendon_blocks(const tdcr_robot* r, tdcr_data* d, const double* x, double* J, int N) {
  model_work* wk = d->work;
  int b = 3 * r->n_disk + 3 * d->n_portion;
  for (int i = 0; i < wk->n_active; i++) {
    int k = wk->active[i];
    tension_column(r, wk, k, J, N, b + i);
    length_row(r, d, x, k, b + i, J, N, b + i);
  }
}

int model_jacobian_analytic(const tdcr_robot* r, tdcr_data* d, const double* x, double* J) {
  model_work* wk = d->work;
  int st = model_residual(r, d, x, wk->f2); /* fills frames, pieces, loads */
  return st ? st : model_jacobian_fresh(r, d, x, J);
}

/* zero the columns the map fills */
static void clear_columns(const tdcr_robot* r, const tdcr_data* d, const colmap* cm, double* J,
                          int N) {
  if (!cm->planar) {
    memset(J, 0, (size_t)N * N * sizeof(double));
    return;
  }
  int n = r->n_disk;
  for (int i = 0; i < N; i++) {
    for (int c = 0; c < n; c++) J[i * N + 3 * c] = 0.0;
    for (int p = 0; p < d->n_portion; p++) J[i * N + 3 * n + 3 * p] = 0.0;
  }
}

static int fill(const tdcr_robot* r, tdcr_data* d, const double* x, double* J, const colmap* cm) {
  model_work* wk = d->work;
  /* N: the row stride, with a displacement-driven solve's tension unknowns */
  int n = r->n_disk, N = model_n_unknown(r, d);
  assert(!(cm->planar && wk->disp_mode));
  double kdir[3] = {cm->ca, cm->sa, 0.0}, mdir[3] = {-cm->sa, cm->ca, 0.0};
  clear_columns(r, d, cm, J, N);
  accumulate(r, wk);
  distal_maps(r, wk);
  for (int c = 1; c <= n; c++) {
    double dpsi[9], dpp[9], dm[9], mel[3], blk[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    model_subsegment_diff(dpsi, dpp, x + 3 * (c - 1), r->seg_length);
    if (cm->planar) { /* the rigid-motion column is linear in (dpsi, dpp) */
      double ps[3], pp[3];
      for (int i = 0; i < 3; i++) {
        ps[i] = cm->ca * dpsi[i] + cm->sa * dpsi[3 + i];
        pp[i] = cm->ca * dpp[i] + cm->sa * dpp[3 + i];
      }
      column(r, d, c, 0, ps, pp, J, N);
    } else {
      for (int a = 0; a < 3; a++) column(r, d, c, a, dpsi, dpp, J, N);
    }
    model_elastic_moment(r, wk, x + 3 * (c - 1), mel, dm);
    int p = wk->portion_of[c];
    if (r->formulation == TDCR_FORM_PAPER) own_moment_paper(r, wk, c, x, dpsi, p, dm, blk);
    if (p >= 0) put_block(cm, J, N, 3 * (c - 1), 3 * n + 3 * p, blk, mdir);
    put_block(cm, J, N, 3 * (c - 1), 3 * (c - 1), dm, kdir);
  }
  constraint_rows(r, d, x, J, N, cm);
  if (wk->disp_mode) tendon_blocks(r, d, x, J, N);
  for (int i = 0; i < N * N; i++)
    if (!isfinite(J[i])) return GSL_EBADFUNC;
  return GSL_SUCCESS;
}

int model_jacobian_fresh(const tdcr_robot* r, tdcr_data* d, const double* x, double* J) {
  colmap cm = {0, 1.0, 0.0};
  return fill(r, d, x, J, &cm);
}

int model_jacobian_planar(const tdcr_robot* r, tdcr_data* d, const double* x, double alpha,
                          double* J) {
  colmap cm = {1, cos(alpha), sin(alpha)};
  return fill(r, d, x, J, &cm);
}

/* ------------------------------------------------------------ by the options */

int model_jacobian_fd(const tdcr_robot* r, tdcr_data* d, const double* x, double* J) {
  model_work* wk = d->work;
  int N = model_n_unknown(r, d), n3p = 3 * r->n_disk + 3 * d->n_portion;
  int st = model_residual(r, d, x, wk->f2);
  if (st) return st;
  memcpy(wk->xh, x, N * sizeof(double));
  for (int c = 0; c < N; c++) {
    /* unknowns are O(1) in 1/m (curvatures), O(1e-3) in N*m (moments) or
       O(1) in N (tensions of a displacement-driven solve) */
    double typ = c < 3 * r->n_disk || c >= n3p ? 1.0 : 1e-3;
    double h = 1.5e-8 * (fabs(x[c]) > typ ? fabs(x[c]) : typ);
    wk->xh[c] = x[c] + h;
    st = model_residual(r, d, wk->xh, wk->f);
    wk->xh[c] = x[c];
    if (st) return st;
    for (int i = 0; i < N; i++) J[i * N + c] = (wk->f[i] - wk->f2[i]) / h;
  }
  return GSL_SUCCESS;
}

int model_jacobian(const tdcr_robot* r, tdcr_data* d, const double* x, double* J) {
  if (d->opts.jacobian == TDCR_JAC_ANALYTIC) return model_jacobian_analytic(r, d, x, J);
  return model_jacobian_fd(r, d, x, J);
}

/* ------------------------------------------------------------ portion measure */

void tdcr_portion_measure(const tdcr_robot* r, tdcr_data* d, int p, int q, double c[3],
                          double* dcdq) {
  assert(d->robot == r && 0 <= p && p < q && q <= r->n_disk);
  double len[TDCR_MAX_BACKBONES], Lm[2 * TDCR_MAX_BACKBONES];
  model_refresh_quadrature(d);
  model_portion_lengths(r, d, d->q, p, q, len);
  model_portion_measure(r, len, d->q, p, q, c);
  if (!dcdq) return;
  int n3 = 3 * r->n_disk;
  memset(dcdq, 0, (size_t)(3 * n3) * sizeof(double));
  measure_map(r, Lm);
  for (int j = p + 1; j <= q; j++) {
    double dc[2][3];
    measure_block(r, d, Lm, d->q + 3 * (j - 1), dc);
    for (int a = 0; a < 3; a++) {
      dcdq[3 * (j - 1) + a] = dc[0][a];
      dcdq[n3 + 3 * (j - 1) + a] = dc[1][a];
    }
    dcdq[2 * n3 + 3 * (j - 1) + 2] = r->seg_length;
  }
}

void tdcr_portion_target_jacobian(const tdcr_robot* r, const tdcr_data* d, int p, double B[9]) {
  assert(d->robot == r && 0 <= p && p < d->n_portion);
  const tdcr_portion* po = d->portion + p;
  row_scale sc = portion_scale(r, (po->q - po->p) * r->seg_length);
  double b[9] = {-sc.K[0], -sc.K[1], 0.0, -sc.K[2], -sc.K[3], 0.0, 0.0, 0.0, -sc.kt};
  memcpy(B, b, sizeof b);
}
