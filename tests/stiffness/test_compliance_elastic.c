/* test_compliance_elastic.c: the compliance of elastic locked portions (locks.model: elastic,
 * model/lock_elastic.c) against closed forms, and its effect on the CMI.
 *
 * A robot locked over its whole length (disks 0 and n), straight, no
 * tension: the rods are springs k = 1 / (L / EA + 2 / k_clamp) at r_bb, so
 * the portion's bending-angle vector resists with K_b = 1.5 k r_bb^2 (three
 * rods 120 deg apart: sum u u^T = 1.5 I) and its twist with T / L
 * (torsion_rigidity T).
 *  - Tip moment about y: constant curvature, rotation M L / (EI + K_b L),
 *    the parallel-axis rigidity of the rods (the lock makes a composite
 *    beam). Linear in M and exact in the PCC discretisation (constant
 *    moment); the nonlinear terms at M = 1e-4 N*m are ~theta^2 ~ 1e-8
 *    relative, so the tolerance is 1e-6 relative.
 *  - Tip moment about z: twist M L / (GJ + T), same tolerance.
 *  - The compliance at the straight state (linear: exact to rounding, 1e-8
 *    relative): under a tip force F the rods' moment is constant along
 *    the portion (they slide in the intermediate disks), so with the
 *    moment balance at each subsegment's base the discrete closed form is
 *    kappa_j = (F (L - s_{j-1}) - M_int) / EI, M_int = K_b theta:
 *    theta = F S1 / (EI + K_b L), dx = (F S2 - M_int L^2 / 2) / EI,
 *    S1 = sum l (L - s_{j-1}), S2 = sum l (L - s_{j-1}) (L - s_{j-1} - l/2).
 *  - The rigid model (the paper's) gives zero tip rotation and a singular
 *    compliance (CMI below the floor); the elastic one gives a finite CMI
 *    above its floor. A partly locked bent shape barely changes.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "tdcr_model.h"
#include "tdcr_stiffness.h"

static tdcr_robot* robot(int lock_model, double clamp, double torsion) {
  tdcr_robot* r = tdcr_robot_create(16, 3, 3, 3);
  if (!r) return NULL;
  r->lock_disk[0] = 0;
  r->lock_disk[1] = 8;
  r->lock_disk[2] = 16;
  r->lock_model = lock_model;
  r->clamp_stiffness = clamp;
  r->torsion_rigidity = torsion;
  if (tdcr_robot_finalize(r, NULL, 0)) {
    tdcr_robot_destroy(r);
    return NULL;
  }
  return r;
}

static double ei(const tdcr_robot* r) {
  return r->EI_c + r->n_backbone * r->EI_b;
}

static double k_bend(const tdcr_robot* r, double lp) {
  double c = lp / r->EA_b + (r->clamp_stiffness > 0 ? 2.0 / r->clamp_stiffness : 0.0);
  return 1.5 * r->pitch_backbone * r->pitch_backbone / c;
}

/* straight, then the whole backbone locked, then the load */
static tdcr_data* locked_straight(const tdcr_robot* r, const tdcr_load* load) {
  tdcr_data* d = tdcr_data_create(r);
  tdcr_step s = {0};
  s.n_lock = 1;
  CHECK(tdcr_solve_step(r, d, &s) == TDCR_OK);
  s.n_lock = 2;
  s.lock[1] = 16;
  CHECK(tdcr_solve_step(r, d, &s) == TDCR_OK);
  if (load) {
    s.n_load = 1;
    s.load[0] = *load;
    CHECK(tdcr_solve_step(r, d, &s) == TDCR_OK);
  }
  return d;
}

static void test_moments(double clamp, double torsion) {
  tdcr_robot* r = robot(TDCR_LOCK_ELASTIC, clamp, torsion);
  double L = r->length, M = 1e-4;
  tdcr_load my = {16, {0, 0, 0}, {0, M, 0}}, mz = {16, {0, 0, 0}, {0, 0, M}};
  tdcr_data* d = locked_straight(r, &my);
  double th = asin(d->rot[9 * 16 + 2]), th_ref = M * L / (ei(r) + k_bend(r, L) * L);
  printf("clamp %.3g N/m: tip rotation %.9e rad, composite beam %.9e rad\n", clamp, th, th_ref);
  CHECK_NEAR(th / th_ref, 1.0, 1e-6);
  tdcr_data_destroy(d);
  d = locked_straight(r, &mz);
  double tw = 0.0, tw_ref = M * L / (r->GJ + torsion);
  for (int j = 0; j < 16; j++) tw += d->q[3 * j + 2] * r->seg_length;
  printf("torsion rigidity %.3g N*m^2: twist %.9e rad, closed form %.9e rad\n", torsion, tw,
         tw_ref);
  CHECK_NEAR(tw / tw_ref, 1.0, 1e-6);
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

static void test_compliance_closed_form(void) {
  tdcr_robot* r = robot(TDCR_LOCK_ELASTIC, 0.0, 2e-3);
  tdcr_compliance_work* w = tdcr_compliance_work_create(r);
  tdcr_data* d = locked_straight(r, NULL);
  double C[36];
  CHECK(tdcr_compliance(r, d, w, C) == TDCR_OK);
  double L = r->length, l = r->seg_length, EI = ei(r), Kb = k_bend(r, L), S1 = 0, S2 = 0;
  for (int j = 1; j <= 16; j++) {
    double a = L - (j - 1) * l;
    S1 += l * a;
    S2 += l * a * (a - l / 2);
  }
  double th = S1 / (EI + Kb * L), dx = (S2 - Kb * th * L * L / 2) / EI;
  printf("compliance: dx/dFx %.9e (%.9e), dthy/dFx %.9e (%.9e), dthy/dMy %.9e (%.9e)\n", C[0], dx,
         C[4 * 6 + 0], th, C[4 * 6 + 4], L / (EI + Kb * L));
  CHECK_NEAR(C[0] / dx, 1.0, 1e-8);
  CHECK_NEAR(C[4 * 6 + 0] / th, 1.0, 1e-8);
  CHECK_NEAR(C[4 * 6 + 4] / (L / (EI + Kb * L)), 1.0, 1e-8);
  CHECK_NEAR(C[5 * 6 + 5] / (L / (r->GJ + 2e-3)), 1.0, 1e-8);
  tdcr_data_destroy(d);
  tdcr_compliance_work_destroy(w);
  tdcr_robot_destroy(r);
}

/* Half locked (disks 0-8), straight: the tip displacement per tip force
 * from the same discrete closed form, with M_int = K_b theta_p (elastic) or
 * theta_p = 0 (rigid): the elastic lock adds the locked half's rotation
 * 1 / K_b times its lever arm, about 7 % of the free half's compliance on
 * this robot (K_b L_p / EI ~ 100). */
static double half_locked_dx(const tdcr_robot* r, int elastic) {
  double L = r->length, l = r->seg_length, EI = ei(r), Lp = 8 * l, S1 = 0, S2 = 0, S3 = 0;
  for (int j = 1; j <= 16; j++) {
    double a = L - (j - 1) * l;
    S2 += l * a * (a - l / 2);
    if (j > 8) continue;
    S1 += l * a;
    S3 += l * (a - l / 2);
  }
  double Kb = k_bend(r, Lp), mint = elastic ? Kb * S1 / (EI + Kb * Lp) : S1 / Lp;
  return (S2 - mint * S3) / EI;
}

static void test_half_locked_straight(void) {
  double C[36], dx[2];
  for (int e = 0; e < 2; e++) {
    tdcr_robot* r = robot(e ? TDCR_LOCK_ELASTIC : TDCR_LOCK_RIGID, 0.0, 0.0);
    tdcr_compliance_work* w = tdcr_compliance_work_create(r);
    tdcr_data* d = tdcr_data_create(r);
    tdcr_step s = {0};
    s.n_lock = 1;
    CHECK(tdcr_solve_step(r, d, &s) == TDCR_OK);
    s.n_lock = 2;
    s.lock[1] = 8;
    CHECK(tdcr_solve_step(r, d, &s) == TDCR_OK);
    CHECK(tdcr_compliance(r, d, w, C) == TDCR_OK);
    dx[e] = half_locked_dx(r, e);
    printf("half locked straight, %s: dx/dFx %.9e m/N (closed form %.9e)\n",
           e ? "elastic" : "rigid", C[0], dx[e]);
    CHECK_NEAR(C[0] / dx[e], 1.0, 1e-8);
    tdcr_data_destroy(d);
    tdcr_compliance_work_destroy(w);
    tdcr_robot_destroy(r);
  }
  printf("half locked straight: the elastic lock adds %.2f %% to dx/dFx\n",
         100 * (dx[1] / dx[0] - 1));
}

/* a bent shape: tension 1.5 N on tendon 1, then locks [0, end], then 2 N */
static void bent_cmi(const tdcr_robot* r, int end, tdcr_cmi* out) {
  tdcr_compliance_work* w = tdcr_compliance_work_create(r);
  tdcr_data* d = tdcr_data_create(r);
  tdcr_step s = {0};
  s.n_lock = 1;
  s.tension[0] = 1.5;
  CHECK(tdcr_solve_step(r, d, &s) == TDCR_OK);
  s.n_lock = 2;
  s.lock[1] = end;
  s.tension[0] = 2.0;
  CHECK(tdcr_solve_step(r, d, &s) == TDCR_OK);
  double C[36];
  CHECK(tdcr_compliance_cmi(r, d, w, C, out) == TDCR_OK);
  tdcr_data_destroy(d);
  tdcr_compliance_work_destroy(w);
}

static void test_cmi(void) {
  tdcr_robot* rigid = robot(TDCR_LOCK_RIGID, 0.0, 0.0);
  tdcr_robot* elastic = robot(TDCR_LOCK_ELASTIC, 0.0, 0.0);
  tdcr_cmi a, b;
  bent_cmi(rigid, 16, &a);
  bent_cmi(elastic, 16, &b);
  printf("fully locked: cmi6 rigid %.3e (below floor %d), elastic %.3e (below floor %d)\n",
         a.cmi6_si, a.below_floor6, b.cmi6_si, b.below_floor6);
  CHECK(a.below_floor6);
  CHECK(!b.below_floor6 && b.cmi6_si > 0.0);
  /* half locked and bent: a softer constraint can only add compliance, so
     rigid <= elastic with the twist held (torsion rigidity 1e4 GJ) <=
     elastic without a twist hold, for every principal compliance */
  tdcr_robot* held = robot(TDCR_LOCK_ELASTIC, 0.0, 1e4 * rigid->GJ);
  tdcr_cmi h;
  bent_cmi(rigid, 8, &a);
  bent_cmi(held, 8, &h);
  printf("half locked, twist held: cmi3 rigid %.6e, elastic %.6e (ratio %.4f), cmi6 ratio %.4f\n",
         a.cmi3_si, h.cmi3_si, h.cmi3_si / a.cmi3_si, h.cmi6_si / a.cmi6_si);
  tdcr_robot_destroy(held);
  /* with no twist hold (the default) the locked half twists like the free
     one: a sideways tip force on the bent robot twists it, so the largest
     translational compliance and the torsional one grow markedly */
  bent_cmi(elastic, 8, &b);
  printf("half locked, no twist hold: cmi3 rigid %.6e, elastic %.6e (ratio %.4f)\n", a.cmi3_si,
         b.cmi3_si, b.cmi3_si / a.cmi3_si);
  printf("  largest translational compliance %.4e -> %.4e m/N, torsional %.4e -> %.4e rad/(N*m)\n",
         a.sv3[0], b.sv3[0], a.sv6[0], b.sv6[0]);
  CHECK(b.sv6[0] > 1.5 * a.sv6[0]); /* the locked half's torsion is no longer held */
  for (int i = 0; i < 3; i++) CHECK(a.sv3[i] <= h.sv3[i] * (1 + 1e-9) && h.sv3[i] <= b.sv3[i]);
  tdcr_robot_destroy(rigid);
  tdcr_robot_destroy(elastic);
}

int main(void) {
  gsl_set_error_handler_off();
  test_moments(0.0, 0.0);
  test_moments(1e5, 0.0);
  tdcr_robot* r = robot(TDCR_LOCK_ELASTIC, 0.0, 0.0);
  double gj = r->GJ;
  tdcr_robot_destroy(r);
  test_moments(0.0, gj);
  test_compliance_closed_form();
  test_half_locked_straight();
  test_cmi();
  return check_report("test_lock_elastic");
}
