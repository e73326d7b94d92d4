/* statics.c: the equilibrium residual of section IV.
 *
 * Unknowns x = [q (3n); M_int (3 per locked portion)], q_j = (kappa_x,
 * kappa_y, epsilon) of subsegment j.
 *
 * Moment rows (3 per subsegment j, N*m, frame of disk j-1): the moment of
 * subsegment j's rods (eq. 14) equals the moment about O_{j-1} of every load
 * distal to the base cut of subsegment j:
 *   M_el(q_j) + g(j) R_j M_int,i - R_{j-1}^T sum_{i>=j} [(a - O_{j-1}) x f + M] = 0.
 * Eq. (10) as printed (formulation `paper`, the default):
 *   M_el = Rz(phi) Ry(theta_j) [0, EI kappa, GJ eps]
 *        = (-EI kappa_y, EI kappa_x, 0) + GJ eps t_j,
 * t_j = R_j e_z the subsegment's distal tangent in frame j-1 (theta_j =
 * kappa l_j; Ry leaves the bending axis alone, so only torsion turns), EI
 * from eq. (12) with the backbone pitch radius r_bb; and R_j = T_j^{j-1}'s
 * rotation in eq. (14): the internal moment is constant in the distal frame
 * of each locked subsegment. Formulation `base-cut` (an option) takes both
 * at the base cross-section, where the balance is written: torsion about
 * the proximal z (GJ eps e_z) and M_int unrotated in frame j-1. Bending is
 * the same in both; they differ only with twist or in locked portions.
 *
 * Tendon loads (partially constrained path, the paper's ref. [18]): straight
 * pieces between holes; at the end disk the full pull -T u_in acts; at a disk
 * the tendon passes through, the hole holds the tendon only sideways, so only
 * the part of the net force T_out u_out - T_in u_in in the disk's plane acts
 * (its component along the disk normal n is removed), plus, with friction,
 * the capstan tension drop T_in - T_out, which the hole's wall carries along
 * its axis n (friction acts along the sliding direction, the hole's axis):
 *   f = P_n (T_out u_out - T_in u_in) - (T_in - T_out) n
 *     = (T_out u_out - T_in u_in) - s n,
 *   s = T_in (1 - u_in . n) - T_out (1 - u_out . n).
 * With mu = 0 this is the published partially constrained force exactly; the
 * second form avoids cancellation (1 - u.n = |u - n|^2 / 2). Disk weights,
 * mechanism weights, external forces and moments act at disk centres.
 *
 * Friction (capstan, a decision the paper leaves open): across disk i the
 * tension changes by exp(-dir mu beta_i), beta_i the angle between the
 * tendon's incoming and outgoing pieces; dir = +1 while a tendon is being
 * loaded (tension drops towards the tip), -1 while unloading. beta is
 * computed from the half angle, 2 asin(sqrt(|u_in - u_out|^2 / 4 + eta^2 / 4)
 * - eta / 2), with eta = 1e-8 so that it is smooth at a straight tendon (the
 * error is below 1e-8 rad per disk).
 *
 * Locked portion rows (3 per portion), and why not eq. (16) literally: with
 * three backbones 120 deg apart, the sum of the three lengths does not
 * change with bending and changes only at second order with twist, so the
 * third length equation has a vanishing gradient at zero twist and the
 * Jacobian is (near-)singular, and a torsional load on a portion locked at
 * zero twist has no solution. Physically, inextensible rods clamped at both
 * ends of a portion cannot let it twist without stretching, so the portion
 * holds its twist. We therefore hold
 *   (a) the two bending (deviatoric) combinations of the backbone lengths,
 *       expressed as the bending-angle vector they imply,
 *         c = -G^{-1} sum_k g_k l_k / r_bb,  g_k = (cos psi_k, sin psi_k) - mean,
 *       G = sum_k g_k (cos psi_k, sin psi_k)^T (c = sum_j l_j kappa_j to first
 *       order); the lengths are the exact ones (quadrature or chord sum);
 *   (b) the total twist sum_j eps_j l_j of the portion,
 * each at its value when the portion formed. M_int's x, y components are the
 * bending moment of the locked rods' axial forces, z the torsional moment
 * holding the twist. Rows are scaled by EI_ref / L_portion and GJ /
 * L_portion, so they are in N*m like the moment rows. With locks.model:
 * elastic (an option) the rows are springs instead, lock_elastic.c.
 */
#include <assert.h>
#include <math.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "model_internal.h"
#include "series.h"

#define FRICTION_ETA 1e-8 /* rad: smoothing of the wrap angle at straight */

static double disk_mass(const tdcr_robot* r, int i) {
  return r->disk_mass[i] + (tdcr_robot_has_lock(r, i) ? r->lock_mass : 0.0);
}

static void hole_positions(const tdcr_robot* r, const model_work* wk, const double* pos,
                           const double* rot, double* hole) {
  int nt = r->n_tendon;
  for (int j = 0; j <= r->n_disk; j++) {
    const double* R = rot + 9 * j;
    for (int k = 0; k < nt; k++) {
      double c = r->pitch_tendon * wk->ct[k];
      double s = r->pitch_tendon * wk->st[k];
      double* h = hole + 3 * (j * nt + k);
      for (int i = 0; i < 3; i++) h[i] = pos[3 * j + i] + c * R[3 * i] + s * R[3 * i + 1];
    }
  }
}

static double unit(double u[3], const double a[3], const double b[3]) {
  for (int i = 0; i < 3; i++) u[i] = b[i] - a[i];
  double n = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]), inv = 1.0 / n;
  for (int i = 0; i < 3; i++) u[i] *= inv;
  return n;
}

/* add force f at point a to disk i's accumulators: force, and moment about
 * the disk's own centre (short arms: no cancellation, see model_residual) */
static inline void add_force(model_work* wk, int i, const double a[3], const double f[3]) {
  const double* O = wk->pos + 3 * i;
  double arm[3] = {a[0] - O[0], a[1] - O[1], a[2] - O[2]}, m[3];
  model_cross(m, arm, f);
  for (int c = 0; c < 3; c++) {
    wk->fcum[3 * i + c] += f[c];
    wk->mcum[3 * i + c] += m[c];
  }
}

/* Tendon k: piece i runs from the hole on disk i-1 to the hole on disk i.
 * Stores each piece's direction, length and tension for jacobian.c. In
 * three passes (pieces, tensions, forces) rather than one loop over disks:
 * only the tensions depend on the previous disk, so the pieces and the
 * capstan factors are independent work the core can overlap. */
static void tendon_forces(const tdcr_robot* r, const tdcr_data* d, model_work* wk, int k) {
  int nt = r->n_tendon, e = r->tendon_end[k];
  double mu = r->friction * wk->fric_signed[k];
  const double* h = wk->hole;
  for (int i = 1; i <= e; i++) /* piece i: hole i-1 to hole i */
    wk->piece_len[i * nt + k] =
        unit(wk->piece_u + 3 * (i * nt + k), h + 3 * ((i - 1) * nt + k), h + 3 * (i * nt + k));
  double T = d->tension[k], cf = 1.0; /* cf: the same per unit base tension */
  wk->piece_T[nt + k] = T;
  wk->piece_c[nt + k] = cf;
  for (int i = 1; i < e; i++) { /* capstan drop across disk i */
    if (mu != 0.0) {
      double fac =
          series_exp(-mu * model_wrap_angle(wk->piece_u + 3 * (i * nt + k),
                                            wk->piece_u + 3 * ((i + 1) * nt + k), NULL, NULL));
      T *= fac;
      cf *= fac;
    }
    wk->piece_T[(i + 1) * nt + k] = T;
    wk->piece_c[(i + 1) * nt + k] = cf;
  }
  for (int i = 1; i <= e; i++) {
    const double* u_in = wk->piece_u + 3 * (i * nt + k);
    double T_in = wk->piece_T[i * nt + k], f[3];
    for (int c = 0; c < 3; c++) f[c] = -T_in * u_in[c]; /* pulls towards disk i-1 */
    if (i < e) {
      const double* u_out = wk->piece_u + 3 * ((i + 1) * nt + k);
      double T_out = wk->piece_T[(i + 1) * nt + k], nrm[3];
      model_disk_normal(nrm, wk->rot + 9 * i);
      double sn = model_pass_normal(T_in, u_in, T_out, u_out, nrm);
      for (int c = 0; c < 3; c++) f[c] += T_out * u_out[c] - sn * nrm[c];
    }
    add_force(wk, i, h + 3 * (i * nt + k), f);
  }
}

/* asin(s) for 0 <= s <= 1; wrap half-angles are small, where the series
 * sum c_k s^(2k+1) to k = 15 (two Estrin octets, series.h) is exact to
 * 8e-20 relative for s <= 0.3 (a 35 deg wrap at one disk) and much cheaper
 * than asin. */
static double wrap_asin(double s) {
  static const double lo[8] = {1.0,           1.0 / 6.0,     3.0 / 40.0,      5.0 / 112.0,
                               35.0 / 1152.0, 63.0 / 2816.0, 231.0 / 13312.0, 143.0 / 10240.0};
  static const double hi[8] = {6435.0 / 557056.0,       12155.0 / 1245184.0,
                               46189.0 / 5505024.0,     88179.0 / 12058624.0,
                               676039.0 / 104857600.0,  1300075.0 / 226492416.0,
                               5014575.0 / 973078528.0, 9694845.0 / 2080374784.0};
  if (s > 0.3) return asin(s > 1.0 ? 1.0 : s);
  double z = s * s, z4 = (z * z) * (z * z);
  return s * (series_poly8(lo, z) + (z4 * z4) * series_poly8(hi, z));
}

/* beta = 2 asin(sigma), sigma = sqrt(|u1 - u2|^2 / 4 + eta'^2) - eta' the
 * smoothed sin(beta / 2), eta' = FRICTION_ETA / 2 (so beta is within eta of
 * the exact angle, as atan2(|u1 x u2|, u1 . u2) smoothed by eta). The half
 * angle needs no cross product, no division and half the series of atan. */
double model_wrap_angle(const double u1[3], const double u2[3], double g1[3], double g2[3]) {
  const double eh = 0.5 * FRICTION_ETA;
  double dv[3] = {u1[0] - u2[0], u1[1] - u2[1], u1[2] - u2[2]};
  double q = sqrt(0.25 * (dv[0] * dv[0] + dv[1] * dv[1] + dv[2] * dv[2]) + eh * eh);
  double sg = q - eh;
  if (g1) {
    /* dbeta = 2 / sqrt(1 - sigma^2) dsigma, dsigma = d(|dv|^2 / 4) / (2 q),
       d(|dv|^2 / 4) = dv . (du1 - du2) / 2 */
    double a = 1.0 / (2.0 * q * sqrt(fmax(1.0 - sg * sg, 1e-300)));
    for (int c = 0; c < 3; c++) {
      g1[c] = a * dv[c];
      g2[c] = -a * dv[c];
    }
  }
  return 2.0 * wrap_asin(sg);
}

/* Weights and external loads: world-fixed forces at disk centres, kept per
 * disk in fw and mp for jacobian.c. */
static void body_loads(const tdcr_robot* r, const tdcr_data* d, model_work* wk) {
  int n = r->n_disk;
  memset(wk->fw, 0, 3 * (n + 2) * sizeof(double));
  memset(wk->mp, 0, 3 * (n + 2) * sizeof(double));
  for (int i = 1; i <= n; i++) {
    double m = disk_mass(r, i);
    for (int c = 0; c < 3; c++) wk->fw[3 * i + c] = m * d->gravity[c];
  }
  for (int l = 0; l < d->n_load; l++) {
    const tdcr_load* ld = d->load + l;
    for (int c = 0; c < 3; c++) {
      wk->fw[3 * ld->disk + c] += ld->force[c];
      wk->mp[3 * ld->disk + c] += ld->moment[c];
    }
  }
  for (int i = 1; i <= n; i++) {
    add_force(wk, i, wk->pos + 3 * i, wk->fw + 3 * i);
    for (int c = 0; c < 3; c++) wk->mcum[3 * i + c] += wk->mp[3 * i + c];
  }
}

/* Elastic moment of subsegment j in the frame of its base (eqs. 10-12). */
int model_elastic_moment(const tdcr_robot* r, const model_work* wk, const double k[3], double m[3],
                         double* dm) {
  double ei = r->EI_c, dex = 0.0, dey = 0.0;
  for (int b = 0; b < r->n_backbone; b++) {
    double cb = wk->cb[b], sb = wk->sb[b];
    double den = 1.0 - r->pitch_backbone * (k[0] * cb + k[1] * sb);
    if (den < 0.05) return -1;
    ei += r->EI_b / den; /* eq. (12): kappa_b = kappa / den */
    double g = r->EI_b * r->pitch_backbone / (den * den);
    dex += g * cb;
    dey += g * sb;
  }
  m[0] = -ei * k[1];
  m[1] = ei * k[0];
  m[2] = r->GJ * k[2];
  if (dm) {
    double D[9] = {-dex * k[1], -ei - dey * k[1], 0.0, ei + dex * k[0], dey * k[0], 0.0, 0.0, 0.0,
                   r->GJ};
    memcpy(dm, D, sizeof D);
  }
  return 0;
}

void model_portion_measure_cs(const tdcr_robot* r, const double* cbs, const double* sbs,
                              const double* len, const double* q, int p, int qd, double c[3]) {
  double cm = 0.0, sm = 0.0;
  int nb = r->n_backbone;
  for (int b = 0; b < nb; b++) {
    cm += cbs[b] / nb;
    sm += sbs[b] / nb;
  }
  double G[4] = {0, 0, 0, 0}, v[2] = {0, 0};
  for (int b = 0; b < nb; b++) {
    double cb = cbs[b], sb = sbs[b];
    double g0 = cb - cm, g1 = sb - sm;
    G[0] += g0 * cb;
    G[1] += g0 * sb;
    G[2] += g1 * cb;
    G[3] += g1 * sb;
    v[0] += g0 * len[b];
    v[1] += g1 * len[b];
  }
  double det = G[0] * G[3] - G[1] * G[2], rb = r->pitch_backbone;
  c[0] = -(G[3] * v[0] - G[1] * v[1]) / (det * rb);
  c[1] = -(-G[2] * v[0] + G[0] * v[1]) / (det * rb);
  c[2] = 0.0;
  if (q)
    for (int j = p + 1; j <= qd; j++) c[2] += q[3 * (j - 1) + 2] * r->seg_length;
}

void model_portion_measure(const tdcr_robot* r, const double* len, const double* q, int p, int qd,
                           double c[3]) {
  double cb[TDCR_MAX_BACKBONES], sb[TDCR_MAX_BACKBONES];
  for (int b = 0; b < r->n_backbone && b < TDCR_MAX_BACKBONES; b++) {
    cb[b] = cos(r->backbone_angle[b]);
    sb[b] = sin(r->backbone_angle[b]);
  }
  model_portion_measure_cs(r, cb, sb, len, q, p, qd, c);
}

static int finite_all(const double* v, int n) {
  for (int i = 0; i < n; i++)
    if (!isfinite(v[i])) return 0;
  return 1;
}

int model_residual(const tdcr_robot* r, tdcr_data* d, const double* x, double* f) {
  model_work* wk = d->work;
  int n = r->n_disk, N = model_n_unknown(r, d);
  wk->n_eval++;
  if (!finite_all(x, N)) return GSL_EBADFUNC;
  model_tendon_set_tensions(r, d, x); /* displacement-driven: tensions are unknowns */
  model_forward(r, x, wk->pos, wk->rot);
  memcpy(wk->res_q, x, 3 * (size_t)n * sizeof(double));
  hole_positions(r, wk, wk->pos, wk->rot, wk->hole);
  memset(wk->fcum, 0, 3 * (n + 2) * sizeof(double));
  memset(wk->mcum, 0, 3 * (n + 2) * sizeof(double));
  for (int k = 0; k < r->n_tendon; k++) tendon_forces(r, d, wk, k);
  body_loads(r, d, wk);
  /* cumulative sums from the tip, moments shifted disk by disk so that
     mcum[j] is the moment about O_{j-1} of every load on disks >= j:
     M_j = M_{j+1} + M_disk_j + (O_j - O_{j-1}) x F_j. Summing about the base
     origin instead would cancel ~|O||F| / |M| ~ 50x of the precision. */
  for (int j = n; j >= 1; j--) {
    const double* O = wk->pos + 3 * j;
    const double* Op = wk->pos + 3 * (j - 1);
    double* F = wk->fcum + 3 * j;
    double* M = wk->mcum + 3 * j;
    for (int c = 0; c < 3; c++) {
      F[c] += F[3 + c];
      M[c] += M[3 + c];
    }
    double dO[3] = {O[0] - Op[0], O[1] - Op[1], O[2] - Op[2]}, t[3];
    model_cross(t, dO, F);
    for (int c = 0; c < 3; c++) M[c] += t[c];
  }
  int paper = r->formulation == TDCR_FORM_PAPER;
  for (int j = 1; j <= n; j++) {
    double loc[3], mel[3], mint[3] = {0.0, 0.0, 0.0}, Rs[9];
    const double* k = x + 3 * (j - 1);
    model_mat_tvec(loc, wk->rot + 9 * (j - 1), wk->mcum + 3 * j);
    if (model_elastic_moment(r, wk, k, mel, NULL)) return GSL_EBADFUNC;
    int p = wk->portion_of[j];
    if (paper) {
      model_subsegment_rotation(Rs, wk->rot + 9 * (j - 1), wk->rot + 9 * j);
      double gje = r->GJ * k[2]; /* eq. (10): torsion about the distal tangent */
      mel[0] += gje * Rs[2];
      mel[1] += gje * Rs[5];
      mel[2] = gje * Rs[8];
      if (p >= 0) model_mat_vec(mint, Rs, x + 3 * n + 3 * p); /* eq. (14) */
    } else if (p >= 0) {
      memcpy(mint, x + 3 * n + 3 * p, sizeof mint);
    }
    for (int c = 0; c < 3; c++) f[3 * (j - 1) + c] = mel[c] + mint[c] - loc[c];
  }
  double ei_ref = r->EI_c + r->n_backbone * r->EI_b;
  for (int p = 0; p < d->n_portion; p++) {
    const tdcr_portion* po = d->portion + p;
    double c[3], lp = (po->q - po->p) * r->seg_length;
    model_portion_lengths(r, d, x, po->p, po->q, wk->len);
    model_portion_measure_cs(r, wk->cb, wk->sb, wk->len, x, po->p, po->q, c);
    double* fp = f + 3 * n + 3 * p;
    if (r->lock_model == TDCR_LOCK_ELASTIC) { /* springs, lock_elastic.c */
      model_portion_rows_elastic(r, lp, c, po->target, x + 3 * n + 3 * p, fp);
      continue;
    }
    fp[0] = (c[0] - po->target[0]) * ei_ref / lp;
    fp[1] = (c[1] - po->target[1]) * ei_ref / lp;
    fp[2] = (c[2] - po->target[2]) * r->GJ / lp;
  }
  if (wk->disp_mode) model_tendon_rows(r, d, f + 3 * n + 3 * d->n_portion);
  return finite_all(f, N) ? GSL_SUCCESS : GSL_EBADFUNC;
}

tdcr_status tdcr_residual(const tdcr_robot* r, tdcr_data* d, const double* x, double* f) {
  assert(d->robot == r);
  model_update_portion_map(r, d);
  model_sync_friction(r, d);
  model_refresh_quadrature(d);
  int st = model_residual(r, d, x, f);
  return st ? model_fail(d, TDCR_ENUMERIC, "residual: non-finite or unphysical state") : TDCR_OK;
}
