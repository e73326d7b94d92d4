/* test_compliance.c: the tip compliance matrix (stiffness/compliance.c) and
 * the CMI (stiffness/cmi.c).
 *
 * - analytic C = -P J^-1 B against central differences of re-solved
 *   equilibria at an unlocked bent state, a locked state, and a state with
 *   gravity, disk masses, friction and pretension;
 * - the straight unlocked robot against the cantilever: the PCC model with
 *   the moment of subsegment j taken at its base gives, exactly,
 *     dx/dfx = l^3/(3 EI) (1 + 3/(4n) - 1/(4n^2))   (sum over subsegments)
 *     dx/dmy = l^2/(2 EI),  dthy/dfx = l^2/(2 EI) (1 + 1/n),
 *     dthy/dmy = l/EI,  dthz/dmz = l/GJ,  dz/dfz = 0 (inextensible)
 *   with EI = EI_c + n_b EI_b at the straight state; checked at n = 16 to
 *   round-off, and the continuum values to the O(1/n) discretisation error
 *   at n = 16 and n = 64;
 * - symmetry at the straight state (exact in each block; the force-moment
 *   coupling is asymmetric by the O(1/n) term above);
 * - CMI > 0 at a bent state, 0 at the straight one, unit relations.
 */
#define _POSIX_C_SOURCE 200809L

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "tdcr_model.h"
#include "tdcr_stiffness.h"

/* Relative tolerance of analytic vs finite-difference compliance, per 3x3
 * block, relative to the block's largest entry. The analytic path uses the
 * analytic J (exact to round-off) and P by central differences (O(1e-12));
 * the FD path (defaults: h bends the tip by 1e-4 rad, re-solves to
 * 1e-12 EI/l = 1.5e-14 N*m) has O(h^2) truncation, ~1e-8 at most, plus the
 * solver's residual over h, a few 1e-9 (measured separately: the error grows
 * as h^2 for larger h and as 1/h for smaller h). Measured here: 2.7e-9 to
 * 8.5e-9 (printed). 1e-7 is about five times the error budget.
 */
#define TOL_FD 1e-7

static double now(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static tdcr_step make_step(int n_lock, const int* lock, double t0, double t1, double t2) {
  tdcr_step s;
  memset(&s, 0, sizeof s);
  s.n_lock = n_lock;
  for (int i = 0; i < n_lock; i++) s.lock[i] = lock[i];
  s.tension[0] = t0;
  s.tension[1] = t1;
  s.tension[2] = t2;
  return s;
}

static tdcr_robot* robot16(int n_disk) {
  tdcr_robot* r = tdcr_robot_create(n_disk, 3, 3, 3);
  if (!r) return NULL;
  r->lock_disk[0] = 0;
  r->lock_disk[1] = n_disk / 2;
  r->lock_disk[2] = n_disk;
  if (tdcr_robot_finalize(r, NULL, 0)) {
    tdcr_robot_destroy(r);
    return NULL;
  }
  return r;
}

static double block_max(const double* C, int bi, int bj) {
  double m = 0.0;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) m = fmax(m, fabs(C[6 * (3 * bi + i) + 3 * bj + j]));
  return m;
}

/* worst |A - B| / max|A| over the four 3x3 blocks */
static double block_rel_diff(const double* A, const double* B) {
  double worst = 0.0;
  for (int bi = 0; bi < 2; bi++)
    for (int bj = 0; bj < 2; bj++) {
      double m = block_max(A, bi, bj), e = 0.0;
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
          int k = 6 * (3 * bi + i) + 3 * bj + j;
          e = fmax(e, fabs(A[k] - B[k]));
        }
      if (m > 0.0) worst = fmax(worst, e / m);
    }
  return worst;
}

static void print_matrix(const char* name, const double* C) {
  printf("%s (rows dx dy dz rx ry rz; columns fx fy fz mx my mz; SI):\n", name);
  for (int i = 0; i < 6; i++) {
    printf("  ");
    for (int j = 0; j < 6; j++) printf(" % .6e", C[6 * i + j]);
    printf("\n");
  }
}

/* Analytic and FD compliance at d's equilibrium; returns their difference. */
static double compare_fd(const char* label, const tdcr_robot* r, tdcr_data* d,
                         tdcr_compliance_work* w) {
  double Ca[36], Cf[36];
  double t0 = now();
  CHECK(tdcr_compliance(r, d, w, Ca) == TDCR_OK);
  double t1 = now(), q0 = d->q[0];
  tdcr_status st = tdcr_compliance_fd(r, d, w, NULL, Cf);
  double t2 = now();
  CHECK(st == TDCR_OK);
  if (st) fprintf(stderr, "%s: %s\n", label, d->errmsg);
  CHECK(d->q[0] == q0); /* state restored */
  CHECK(d->converged);
  double e = block_rel_diff(Ca, Cf);
  printf(
      "%s: analytic vs FD compliance, worst block-relative difference %.2e (tol %.0e); "
      "time analytic %.3f ms, FD %.3f ms (this build)\n",
      label, e, TOL_FD, 1e3 * (t1 - t0), 1e3 * (t2 - t1));
  CHECK(e < TOL_FD);
  return e;
}

static void test_fd_states(void) {
  tdcr_robot* r = robot16(16);
  CHECK(r != NULL);
  if (!r) return;
  double tau = tdcr_tau_quarter(r);
  tdcr_data* d = tdcr_data_create(r);
  tdcr_compliance_work* w = tdcr_compliance_work_create(r);
  CHECK(d && w);
  int l0[] = {0}, l08[] = {0, 8};

  /* unlocked, bent to about 45 deg in a 3D plane */
  tdcr_step s1 = make_step(1, l0, 0.5 * tau, 0.2 * tau, 0.0);
  CHECK(tdcr_solve_step(r, d, &s1) == TDCR_OK);
  compare_fd("unlocked", r, d, w);

  /* locked: C-shape proximal portion locked, then tendon 2 */
  tdcr_step s2 = make_step(2, l08, 0.0, 0.6 * tau, 0.0);
  CHECK(tdcr_solve_step(r, d, &s2) == TDCR_OK);
  compare_fd("locked {0,8}", r, d, w);

  /* gravity, disk and lock masses, friction, pretension, an existing tip load */
  tdcr_robot* g = tdcr_robot_copy(r);
  CHECK(g != NULL);
  for (int j = 1; j <= g->n_disk; j++) g->disk_mass[j] = 2e-3;
  g->lock_mass = 3e-3;
  g->friction = 0.1;
  g->pretension = 0.5;
  CHECK(tdcr_robot_finalize(g, NULL, 0) == TDCR_OK);
  tdcr_data* dg = tdcr_data_create(g);
  tdcr_compliance_work* wg = tdcr_compliance_work_create(g);
  tdcr_step g1 = make_step(1, l0, 0.8 * tau, 0.0, 0.0);
  g1.gravity[1] = -9.81;
  tdcr_step g2 = make_step(2, l08, 0.3 * tau, 0.5 * tau, 0.0);
  g2.gravity[1] = -9.81;
  g2.n_load = 1;
  g2.load[0].disk = 16;
  g2.load[0].force[2] = -0.02;
  CHECK(tdcr_solve_step(g, dg, &g1) == TDCR_OK);
  CHECK(tdcr_solve_step(g, dg, &g2) == TDCR_OK);
  CHECK(dg->fric_dir[0] == -1 && dg->fric_dir[1] == 1);
  compare_fd("gravity+friction {0,8}", g, dg, wg);

  tdcr_compliance_work_destroy(wg);
  tdcr_data_destroy(dg);
  tdcr_robot_destroy(g);
  tdcr_compliance_work_destroy(w);
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

/* Straight unlocked robot of n subsegments: C against the discrete and the
 * continuum cantilever. Returns the relative error of dx/dfx against
 * l^3/(3 EI). */
static double cantilever(int n, int print) {
  tdcr_robot* r = robot16(n);
  CHECK(r != NULL);
  if (!r) return NAN;
  tdcr_data* d = tdcr_data_create(r);
  tdcr_compliance_work* w = tdcr_compliance_work_create(r);
  int l0[] = {0};
  tdcr_step s = make_step(1, l0, 0.0, 0.0, 0.0);
  CHECK(tdcr_solve_step(r, d, &s) == TDCR_OK);
  double C[36];
  CHECK(tdcr_compliance(r, d, w, C) == TDCR_OK);
  if (print) print_matrix("straight unlocked robot, n = 16", C);
  double l = r->length, ei = r->EI_c + r->n_backbone * r->EI_b, gj = r->GJ, dn = n;
  double cxx = l * l * l / (3.0 * ei), cxm = l * l / (2.0 * ei);
  double disc = cxx * (1.0 + 3.0 / (4.0 * dn) - 1.0 / (4.0 * dn * dn));
  double rel = 1e-7;                                            /* J by forward differences */
  CHECK_NEAR(C[0], disc, rel * disc);                           /* dx/dfx */
  CHECK_NEAR(C[7], disc, rel * disc);                           /* dy/dfy */
  CHECK_NEAR(C[14], 0.0, 1e-9 * disc);                          /* dz/dfz */
  CHECK_NEAR(C[4], cxm, rel * cxm);                             /* dx/dmy */
  CHECK_NEAR(C[6 * 4 + 0], cxm * (1.0 + 1.0 / dn), rel * cxm);  /* rot_y/dfx */
  CHECK_NEAR(C[6 * 1 + 3], -cxm, rel * cxm);                    /* dy/dmx */
  CHECK_NEAR(C[6 * 3 + 1], -cxm * (1.0 + 1.0 / dn), rel * cxm); /* rot_x/dfy */
  CHECK_NEAR(C[6 * 3 + 3], l / ei, rel * l / ei);               /* rot_x/dmx */
  CHECK_NEAR(C[6 * 4 + 4], l / ei, rel * l / ei);
  CHECK_NEAR(C[6 * 5 + 5], l / gj, rel * l / gj); /* torsion */
  /* symmetry: each diagonal block exactly (to the FD noise of J) */
  double asym = 0.0;
  for (int i = 0; i < 6; i++)
    for (int j = 0; j < 6; j++) {
      if ((i < 3) != (j < 3)) continue;
      asym = fmax(asym, fabs(C[6 * i + j] - C[6 * j + i]) / block_max(C, i / 3, j / 3));
    }
  CHECK(asym < 1e-7);
  /* coupling blocks: asymmetric by the discretisation term l^2/(2 EI n) */
  double ac = fabs(C[6 * 4 + 0] - C[4]) / cxm;
  CHECK_NEAR(ac, 1.0 / dn, 1e-6);
  double err = fabs(C[0] - cxx) / cxx;
  if (print)
    printf(
        "n = %d: dx/dfx = %.9e m/N, continuum l^3/(3EI) = %.9e m/N, rel. diff %.4f "
        "(discrete formula 3/(4n) - 1/(4n^2) = %.4f); symmetry of diagonal blocks %.1e, "
        "force-moment coupling asymmetry %.4f (= 1/n)\n",
        n, C[0], cxx, err, 3.0 / (4.0 * dn) - 1.0 / (4.0 * dn * dn), asym, ac);
  /* straight: inextensible, so dz = 0 and C is singular: CMI = 0 */
  tdcr_cmi m;
  CHECK(tdcr_cmi_compute(C, &m) == TDCR_OK);
  CHECK(m.sv6[5] < 1e-9 * m.sv6[0]);
  tdcr_compliance_work_destroy(w);
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
  return err;
}

static void test_cantilever(void) {
  double e16 = cantilever(16, 1), e64 = cantilever(64, 1);
  /* continuum value within the O(1/n) term: 3/(4n) = 4.7 % at n = 16 */
  CHECK(e16 < 0.05);
  CHECK(e64 < 0.0125);
  /* first-order convergence: a quarter of the error at four times the disks */
  CHECK_NEAR(e16 / e64, 4.0, 0.1);
}

static void test_cmi(void) {
  tdcr_robot* r = robot16(16);
  CHECK(r != NULL);
  if (!r) return;
  double tau = tdcr_tau_quarter(r);
  tdcr_data* d = tdcr_data_create(r);
  tdcr_compliance_work* w = tdcr_compliance_work_create(r);
  int l0[] = {0};
  tdcr_step s = make_step(1, l0, tau, 0.0, 0.0);
  CHECK(tdcr_solve_step(r, d, &s) == TDCR_OK);
  double C[36];
  CHECK(tdcr_compliance(r, d, w, C) == TDCR_OK);
  tdcr_cmi m;
  CHECK(tdcr_cmi_compute(C, &m) == TDCR_OK);
  CHECK(m.cmi6_si > 0.0 && m.cmi3_si > 0.0);
  /* det C is independent of the length unit; cmi3 scales by 1e9 */
  CHECK_NEAR(m.cmi6_mm / m.cmi6_si, 1.0, 1e-9);
  CHECK_NEAR(m.cmi3_mm / m.cmi3_si, 1e9, 1e-3);
  CHECK_NEAR(m.log10_cmi3_mm - m.log10_cmi3_si, 9.0, 1e-12);
  /* principal directions: unit vectors, U sv V^T reproduces the block */
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) {
      double s3 = 0.0;
      for (int k = 0; k < 3; k++) s3 += m.u3[3 * k + i] * m.sv3[k] * m.v3[3 * k + j];
      CHECK_NEAR(s3, C[6 * i + j], 1e-9 * m.sv3[0]);
    }
  printf("unlocked C-shape (tau = %.6f N on tendon 1, 16 disks, 240 mm, locks {0}):\n", tau);
  print_matrix("C", C);
  printf("  cmi6 = %.6e rad^3/N^6 (SI: m, N, N*m, rad), log10 %.4f\n", m.cmi6_si, m.log10_cmi6_si);
  printf("  cmi6 = %.6e rad^3/N^6 (mm, N, N*mm, rad), log10 %.4f\n", m.cmi6_mm, m.log10_cmi6_mm);
  printf("  cmi3 = %.6e m^3/N^3, log10 %.4f\n", m.cmi3_si, m.log10_cmi3_si);
  printf("  cmi3 = %.6e mm^3/N^3, log10 %.4f\n", m.cmi3_mm, m.log10_cmi3_mm);
  printf("  principal translational compliances %.4e %.4e %.4e m/N\n", m.sv3[0], m.sv3[1],
         m.sv3[2]);
  for (int i = 0; i < 3; i++)
    printf("    direction %d: (% .4f, % .4f, % .4f)\n", i + 1, m.u3[3 * i], m.u3[3 * i + 1],
           m.u3[3 * i + 2]);
  printf("  singular values of C (SI) %.3e %.3e %.3e %.3e %.3e %.3e\n", m.sv6[0], m.sv6[1],
         m.sv6[2], m.sv6[3], m.sv6[4], m.sv6[5]);
  tdcr_compliance_work_destroy(w);
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

static void test_errors(void) {
  tdcr_robot* r = robot16(16);
  CHECK(r != NULL);
  if (!r) return;
  tdcr_data* d = tdcr_data_create(r);
  tdcr_compliance_work* w = tdcr_compliance_work_create(r);
  double C[36];
  d->converged = 0;
  CHECK(tdcr_compliance(r, d, w, C) == TDCR_EINVAL);
  d->converged = 1;
  /* FD path needs an engaged lock (fresh data has none) */
  CHECK(tdcr_compliance_fd(r, d, w, NULL, C) == TDCR_EINVAL);
  double bad[36] = {0};
  bad[3] = NAN;
  tdcr_cmi m;
  CHECK(tdcr_cmi_compute(bad, &m) == TDCR_EINVAL);
  tdcr_compliance_work_destroy(NULL);
  tdcr_compliance_work_destroy(w);
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r);
}

int main(void) {
  gsl_set_error_handler_off();
  test_cantilever();
  test_fd_states();
  test_cmi();
  test_errors();
  return check_report("test_compliance");
}
