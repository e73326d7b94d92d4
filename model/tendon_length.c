/* tendon_length.c: the tendons' path lengths, the displacement each one
 * reports, and the rows and Jacobian blocks of a displacement-driven solve.
 *
 * A tendon's path is the chain of straight pieces between its holes, from
 * the hole on disk 0 to the hole on its end disk e (statics.c, partially
 * constrained tendons), so its length is L = sum_i l_i. The reference is the
 * straight, unloaded robot, where every piece is one subsegment long:
 * L0 = e l/n. A tendon's displacement (CONVENTIONS.md, Tendon inputs) is
 * how far it is pulled in at the base:
 *   delta = (L0 - L) + sum_i T_i l_i / EA,
 * the path-length change plus, with tendons.axial_stiffness EA, the stretch
 * of each piece under its own tension T_i = T c_i (c_i the capstan factor
 * of statics.c; c_i = 1 without friction, so the stretch is T L / EA).
 *
 * In a displacement-driven solve the taut tendons' base tensions are
 * unknowns, after q and the portions' moments, and each taut tendon adds the
 * row K (delta(q, T) - delta_given), K = EI_ref / (l r_d) (the robot's
 * bending stiffness through one tendon's lever arm, so the row is in N*m
 * like the moment rows and a length mismatch e reads as the moment that
 * bends the robot by e / r_d), plus r_d EA / l with elastic tendons (so a
 * row at the tolerance also bounds the tension error by tol / r_d). Slack
 * tendons carry tension 0 and no row (solve.c decides which are slack).
 *
 * Why elasticity matters: with inextensible tendons and backbone, a common
 * change of all tensions changes the lengths only at second order (three
 * tendons around the axis: sum_k r_d cos(psi_k - phi) = 0), so the
 * displacements hardly determine it: on Case 1 two equilibria 2.6e-4 m apart
 * with tensions 0.49 N apart have displacements within 6e-8 m. Any real
 * tendon's stretch (T l / EA ~ 2e-5 m at 0.5 N for EA 5000 N) is far above
 * that and makes the tensions well determined (docs/displacement.md).
 *
 * Jacobian: the residual is linear in each base tension (every piece's
 * tension is T c_i, the capstan factors depend on the geometry only), so a
 * tension column is the moment rows of the tendon's loads at unit base
 * tension. A length row depends on subsegment c only through piece c (the
 * pieces beyond move rigidly with disk c-1's frame, jacobian.c) and, with
 * friction and EA, through the capstan factors of the pieces from c on.
 * Checked against finite differences in tests/model/test_displacement.c.
 */
#include <math.h>
#include <string.h>

#include "model_internal.h"
#include "series.h"

double model_tendon_row_scale(const tdcr_robot* r) {
  double k = (r->EI_c + r->n_backbone * r->EI_b) / (r->length * r->pitch_tendon);
  /* with elastic tendons, at least r_d EA / l: then a row at the tolerance
     means a tension error of at most tol / r_d, as in the moment rows */
  if (r->tendon_stiffness > 0.0) k += r->pitch_tendon * r->tendon_stiffness / r->length;
  return k;
}

static double straight_length(const tdcr_robot* r, int k) {
  return r->tendon_end[k] * r->seg_length;
}

static int base_index(const tdcr_robot* r, const tdcr_data* d) {
  return 3 * r->n_disk + 3 * d->n_portion;
}

void model_tendon_set_tensions(const tdcr_robot* r, tdcr_data* d, const double* x) {
  const model_work* wk = d->work;
  if (!wk->disp_mode) return;
  int b = base_index(r, d);
  for (int k = 0; k < r->n_tendon; k++) d->tension[k] = 0.0;
  for (int i = 0; i < wk->n_active; i++) d->tension[wk->active[i]] = x[b + i];
}

void model_tendon_rows(const tdcr_robot* r, const tdcr_data* d, double* f) {
  const model_work* wk = d->work;
  int nt = r->n_tendon;
  double K = model_tendon_row_scale(r), ea = r->tendon_stiffness;
  for (int i = 0; i < wk->n_active; i++) {
    int k = wk->active[i], e = r->tendon_end[k];
    double L = 0.0, cl = 0.0;
    for (int j = 1; j <= e; j++) {
      L += wk->piece_len[j * nt + k];
      cl += wk->piece_c[j * nt + k] * wk->piece_len[j * nt + k];
    }
    double stretch = ea > 0.0 ? d->tension[k] * cl / ea : 0.0;
    f[i] = K * (straight_length(r, k) - L + stretch - wk->disp_target[k]);
  }
}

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

void model_tendon_jacobian(const tdcr_robot* r, tdcr_data* d, const double* x, double* J, int N) {
  model_work* wk = d->work;
  int b = base_index(r, d);
  for (int i = 0; i < wk->n_active; i++) {
    int k = wk->active[i];
    tension_column(r, wk, k, J, N, b + i);
    length_row(r, d, x, k, b + i, J, N, b + i);
  }
}

void model_tendon_path(const tdcr_robot* r, const tdcr_data* d, const double* pos,
                       const double* rot, int k, double* L, double* cl) {
  const model_work* wk = d->work;
  double mu = r->friction * wk->fric_signed[k];
  double cx = r->pitch_tendon * wk->ct[k], sx = r->pitch_tendon * wk->st[k];
  double hp[3], up[3] = {0.0, 0.0, 1.0}, cf = 1.0;
  *L = *cl = 0.0;
  for (int i = 0; i < 3; i++) hp[i] = pos[i] + cx * rot[3 * i] + sx * rot[3 * i + 1];
  for (int j = 1; j <= r->tendon_end[k]; j++) {
    const double* R = rot + 9 * j;
    double h[3], u[3];
    for (int i = 0; i < 3; i++) {
      h[i] = pos[3 * j + i] + cx * R[3 * i] + sx * R[3 * i + 1];
      u[i] = h[i] - hp[i];
    }
    double l = sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
    for (int i = 0; i < 3; i++) u[i] /= l;
    /* the capstan drop across disk j-1, as tendon_forces in statics.c */
    if (j >= 2 && mu != 0.0) cf *= series_exp(-mu * model_wrap_angle(up, u, NULL, NULL));
    *L += l;
    *cl += cf * l;
    memcpy(hp, h, sizeof hp);
    memcpy(up, u, sizeof up);
  }
}

void model_tendon_report(const tdcr_robot* r, tdcr_data* d) {
  double ea = r->tendon_stiffness;
  for (int k = 0; k < r->n_tendon; k++) {
    double L, cl;
    model_tendon_path(r, d, d->pos, d->rot, k, &L, &cl);
    d->displacement[k] = straight_length(r, k) - L + (ea > 0.0 ? d->tension[k] * cl / ea : 0.0);
  }
}
