/* lock_elastic.c: the elastic locked portion (robot key locks.model: elastic).
 *
 * The paper takes the passive rods as inextensible, so a locked portion's
 * lengths are exact constraints and a fully locked robot is rigid: its tip
 * compliance is singular and its CMI is zero, a number that only says the
 * model has no stiffness to give. The elastic option keeps the same unknowns
 * and rows (statics.c) but replaces each constraint by a spring:
 *
 *   bending: the rods clamped at both ends of a portion of length L are
 *     axial springs k = 1 / (L / (E A) + 2 / k_clamp) (two clamps in series
 *     with the rod). A change dc of the portion's bending-angle vector
 *     stretches rod k by -r_bb u_k . dc (u_k its direction in the disk), so
 *     the rods' energy is dc^T K_b dc / 2 with K_b = k r_bb^2 sum_k u_k u_k^T,
 *     the parallel-axis stiffness of the rods about the centre line.
 *     Their moment is M_y = (K_b dc)_x, M_x = -(K_b dc)_y, with the sign of the
 *     backbone's own M_el = EI (-kappa_y, kappa_x) (eq. 10), so the portion
 *     bends like a composite beam of rigidity EI + L K_b (tested).
 *   twist: at first order the rods' stretch does not resist twist. A twist
 *     of a straight portion lengthens a rod only at second order, and in a
 *     bent portion it shifts every rod's length like a bend about the
 *     perpendicular axis, which that bend can undo without stretching any
 *     rod (the three length changes always sum to zero). What holds twist,
 *     beyond the rods' and backbone's GJ already in eq. (10), is the lock
 *     mechanism itself: torsion_rigidity / L (default 0, none).
 *
 * Rows: f = K (c - target) - (M_y, -M_x, M_z), in N*m like the moment rows;
 * M is the internal moment in each locked subsegment's frame (eq. 14).
 */
#include <math.h>

#include "model_internal.h"

void model_lock_stiffness(const tdcr_robot* r, double lp, double Kb[4], double* kt) {
  double compliance = lp / r->EA_b; /* m/N of one rod */
  if (r->clamp_stiffness > 0.0) compliance += 2.0 / r->clamp_stiffness;
  double k = 1.0 / compliance, rb2 = r->pitch_backbone * r->pitch_backbone;
  Kb[0] = Kb[1] = Kb[2] = Kb[3] = 0.0;
  for (int b = 0; b < r->n_backbone; b++) {
    double u0 = cos(r->backbone_angle[b]), u1 = sin(r->backbone_angle[b]);
    Kb[0] += k * rb2 * u0 * u0;
    Kb[1] += k * rb2 * u0 * u1;
    Kb[3] += k * rb2 * u1 * u1;
  }
  Kb[2] = Kb[1];
  *kt = r->torsion_rigidity / lp;
}

void model_portion_rows_elastic(const tdcr_robot* r, double lp, const double c[3],
                                const double target[3], const double M[3], double f[3]) {
  double Kb[4], kt, dc[2] = {c[0] - target[0], c[1] - target[1]};
  model_lock_stiffness(r, lp, Kb, &kt);
  f[0] = Kb[0] * dc[0] + Kb[1] * dc[1] - M[1];
  f[1] = Kb[2] * dc[0] + Kb[3] * dc[1] + M[0];
  f[2] = kt * (c[2] - target[2]) - M[2];
}
