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
 *
 * This file has the rows (statics.c calls them, so it comes before it);
 * the Jacobian blocks are in jacobian.c, the reported displacement in
 * tendon_report.c.
 */
#include <math.h>
#include <string.h>

#include "model_internal.h"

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
