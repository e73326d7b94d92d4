/* test_cosserat_compliance.c: the Cosserat model's tip compliance
 * (tdcr_cosserat_compliance, the implicit function theorem on the shooting).
 *
 * - the cantilever: the straight, unloaded robot (no tension, weightless
 *   disks) against the closed forms of a clamped rod, with EI = EI_c + n_b
 *   EI_b and GJ the robot's: dx/dfx = L^3/(3EI), dx/dmy = dthy/dfx =
 *   L^2/(2EI), dthy/dmy = L/EI, dthz/dmz = L/GJ, dz/dfz = 0 (Kirchhoff) or
 *   L/EA (with extension), and dx/dfx + L/GA with shear. The linearisation
 *   about the straight rod has polynomial solutions (moment linear, angle
 *   quadratic, deflection cubic in s), which RK4 integrates exactly: the
 *   check is to round-off (1e-10 relative).
 * - against central differences of re-solved equilibria with +-h of each
 *   wrench component added on the tip disk, at bent, locked states with
 *   gravity, with and without friction, and with a tip load already on.
 * - symmetry: without friction the problem is conservative (elastic energy,
 *   the tendons' T times their lengths at fixed base tension, the held
 *   lengths as holonomic constraints, dead weights and dead tip forces), so
 *   at an equilibrium C = G H^-1 G^T is symmetric, G the tip pose's
 *   derivative, H the energy's Hessian; the RK4 map is not exactly a
 *   gradient system, so the asymmetry is of the discretisation's order and
 *   shrinks as h^4 with the steps per subsegment (checked). Capstan friction
 *   is not conservative: C is then measurably asymmetric (checked too).
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "cos_fixture.h"
#include "tdcr_cosserat.h"

/* max |a_ij| over the 3x3 block (bi, bj) of a 6x6 */
static double block_max(const double* A, int bi, int bj) {
  double m = 0.0;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++) m = fmax(m, fabs(A[6 * (3 * bi + i) + 3 * bj + j]));
  return m;
}

/* worst over the four blocks of |A - B| relative to the block's largest |B| */
static double block_rel_err(const double* A, const double* B) {
  double worst = 0.0;
  for (int bi = 0; bi < 2; bi++)
    for (int bj = 0; bj < 2; bj++) {
      double m = block_max(B, bi, bj), e = 0.0;
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) {
          int k = 6 * (3 * bi + i) + 3 * bj + j;
          e = fmax(e, fabs(A[k] - B[k]));
        }
      worst = fmax(worst, e / m);
    }
  return worst;
}

/* asymmetry: the diagonal blocks against their transposes, and the force-
 * moment coupling blocks against each other's transpose, relative to the
 * largest entry of the blocks compared */
static double asymmetry(const double* C) {
  double worst = 0.0;
  for (int bi = 0; bi < 2; bi++)
    for (int bj = bi; bj < 2; bj++) {
      double m = fmax(block_max(C, bi, bj), block_max(C, bj, bi)), e = 0.0;
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
          e = fmax(e, fabs(C[6 * (3 * bi + i) + 3 * bj + j] - C[6 * (3 * bj + j) + 3 * bi + i]));
      worst = fmax(worst, e / m);
    }
  return worst;
}

/* ------------------------------------------------------------ cantilever */

static void test_cantilever(int ext) {
  tdcr_robot* r = cos_fixture(16, 0.0, 0.0, "[0]");
  CHECK(r != NULL);
  if (!r) return;
  tdcr_cosserat_opts o;
  tdcr_cosserat_opts_default(&o);
  o.shear_extension = ext;
  tdcr_cosserat_data* d = tdcr_cosserat_data_create(r, &o);
  int l0[1] = {0};
  tdcr_step s = cos_step(1, l0, 0, 0, 0);
  CHECK(tdcr_cosserat_solve_step(r, d, &s) == TDCR_OK);
  double C[36], dC[36];
  CHECK(tdcr_cosserat_compliance(r, d, C, dC) == TDCR_OK);
  double L = r->length, EI = r->EI_c + r->n_backbone * r->EI_b, GJ = r->GJ;
  double ro = r->r_central, Ac = 3.14159265358979323846 * ro * ro;
  double GA = r->shear * Ac, EA = r->youngs * Ac;
  double cxx = L * L * L / (3.0 * EI) + (ext ? L / GA : 0.0), cxm = L * L / (2.0 * EI);
  double tol = 1e-10;
  CHECK_NEAR(C[0] / cxx, 1.0, tol);              /* dx/dfx */
  CHECK_NEAR(C[7] / cxx, 1.0, tol);              /* dy/dfy */
  CHECK_NEAR(C[4] / cxm, 1.0, tol);              /* dx/dmy */
  CHECK_NEAR(C[6 * 4 + 0] / cxm, 1.0, tol);      /* dthy/dfx */
  CHECK_NEAR(-C[6 * 1 + 3] / cxm, 1.0, tol);     /* dy/dmx = -L^2/(2EI) */
  CHECK_NEAR(C[6 * 4 + 4] / (L / EI), 1.0, tol); /* dthy/dmy */
  CHECK_NEAR(C[6 * 3 + 3] / (L / EI), 1.0, tol); /* dthx/dmx */
  CHECK_NEAR(C[6 * 5 + 5] / (L / GJ), 1.0, tol); /* dthz/dmz */
  if (ext)
    CHECK_NEAR(C[6 * 2 + 2] / (L / EA), 1.0, tol);
  else
    CHECK_NEAR(C[6 * 2 + 2], 0.0, 1e-12 * cxx);
  CHECK(asymmetry(C) < 1e-10);
  double fl = 0.0;
  for (int i = 0; i < 36; i++) fl = fmax(fl, fabs(dC[i]));
  CHECK(fl > 0.0 && fl < 1e-12 * cxx); /* the floor: rounding, tiny */
  printf(
      "cantilever%s: dx/dfx %.10e (L^3/3EI%s %.10e), dthy/dmy %.10e (L/EI %.10e), dthz/dmz "
      "%.10e (L/GJ %.10e), asymmetry %.1e, floor %.1e m/N\n",
      ext ? " (shear, extension)" : "", C[0], ext ? " + L/GA" : "", cxx, C[28], L / EI, C[35],
      L / GJ, asymmetry(C), fl);
  tdcr_cosserat_data_destroy(d);
  tdcr_robot_destroy(r);
}

/* ------------------------------------------------------------ finite differences */

typedef struct scene {
  int n_step;
  tdcr_step step[3];
} scene;

/* two steps: bend with tendon 1 from the base, lock disks 0 and 8, then
 * pull tendons 2 and 3; gravity along -x on the second; optionally a tip
 * force and moment already on the second step */
static scene make_scene(int tip_load) {
  scene sc;
  memset(&sc, 0, sizeof sc);
  int l1[1] = {0}, l2[2] = {0, 8};
  sc.n_step = 2;
  sc.step[0] = cos_step(1, l1, 1.2, 0.0, 0.0);
  sc.step[1] = cos_step(2, l2, 1.2, 1.0, 0.6);
  sc.step[1].gravity[0] = -9.81;
  if (tip_load) {
    sc.step[1].n_load = 1;
    sc.step[1].load[0].disk = 16;
    sc.step[1].load[0].force[1] = 0.03;
    sc.step[1].load[0].moment[0] = 0.002;
  }
  return sc;
}

static int run(const tdcr_robot* r, tdcr_cosserat_data* d, const scene* sc) {
  tdcr_cosserat_data_reset(r, d);
  for (int k = 0; k < sc->n_step; k++)
    if (tdcr_cosserat_solve_step(r, d, sc->step + k) != TDCR_OK) return -1;
  return 0;
}

/* rotation vector of Ra Rb^T (rows), by the exact log */
static void rot_log(const double* Ra, const double* Rb, double w[3]) {
  double M[9];
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      M[3 * i + j] =
          Ra[3 * i] * Rb[3 * j] + Ra[3 * i + 1] * Rb[3 * j + 1] + Ra[3 * i + 2] * Rb[3 * j + 2];
  double c = 0.5 * (M[0] + M[4] + M[8] - 1.0), th = acos(fmax(-1.0, fmin(1.0, c)));
  double k = th < 1e-12 ? 0.5 : th / (2.0 * sin(th));
  w[0] = k * (M[7] - M[5]);
  w[1] = k * (M[2] - M[6]);
  w[2] = k * (M[3] - M[1]);
}

/* C by central differences: the scene re-solved from the straight start
 * with +-h e_c on the tip disk of the last step */
static int fd_compliance(const tdcr_robot* r, tdcr_cosserat_data* d, const scene* sc, double hf,
                         double hm, double C[36]) {
  int n = r->n_disk;
  for (int c = 0; c < 6; c++) {
    double pos[2][3], rot[2][9], h = c < 3 ? hf : hm;
    for (int sg = 0; sg < 2; sg++) {
      scene s2 = *sc;
      tdcr_step* last = s2.step + s2.n_step - 1;
      tdcr_load* ld = last->load + last->n_load++;
      memset(ld, 0, sizeof *ld);
      ld->disk = n;
      (c < 3 ? ld->force : ld->moment)[c % 3] = sg ? -h : h;
      if (run(r, d, &s2)) return -1;
      memcpy(pos[sg], d->pos + 3 * n, sizeof pos[sg]);
      memcpy(rot[sg], d->rot + 9 * n, sizeof rot[sg]);
    }
    double w[3];
    rot_log(rot[0], rot[1], w);
    for (int i = 0; i < 3; i++) {
      C[6 * i + c] = (pos[0][i] - pos[1][i]) / (2.0 * h);
      C[6 * (3 + i) + c] = w[i] / (2.0 * h);
    }
  }
  return 0;
}

/* Tolerance against the differences: truncation O(h^2) with h bending the
 * tip by 1e-4 rad (~1e-8 relative) plus the re-solves' residual (1e-14
 * N*m) over the step h (1.5e-6 N*m for moments, h L for forces): ~1e-8;
 * 1e-7 for the constants. Plus the tip frame's departure from orthogonality
 * (RK4 does not keep R orthogonal: |R R^T - I| = 1.4e-6 at 2 steps per
 * subsegment): the rotation vector of a not quite orthogonal frame is only
 * defined to that, and the analytic dR R^T and the differenced log(R+ R-^T)
 * read it differently. Measured: the rotation rows differ by 4.6e-7 at 2
 * steps, 2e-8 at 4, 9e-10 at 8, as the orthogonality error (1.4e-6, 6e-8,
 * 3e-9) falls; the displacement rows by less than 1e-8 throughout. */
#define TOL_FD 1e-7

/* max |R R^T - I| */
static double orth_err(const double* R) {
  double e = 0.0;
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      e = fmax(e, fabs(R[3 * i] * R[3 * j] + R[3 * i + 1] * R[3 * j + 1] +
                       R[3 * i + 2] * R[3 * j + 2] - (i == j)));
  return e;
}

static void test_fd(double friction, int tip_load, double* asym_out) {
  tdcr_robot* r = cos_fixture(16, 0.004, friction, "[0, 8]");
  CHECK(r != NULL);
  if (!r) return;
  tdcr_cosserat_opts o;
  tdcr_cosserat_opts_default(&o);
  o.tol_residual = 1e-14;
  tdcr_cosserat_data* d = tdcr_cosserat_data_create(r, &o);
  scene sc = make_scene(tip_load);
  double C[36], Cf[36];
  CHECK(run(r, d, &sc) == 0);
  CHECK(tdcr_cosserat_compliance(r, d, C, NULL) == TDCR_OK);
  double L = r->length, EI = r->EI_c + r->n_backbone * r->EI_b;
  CHECK(fd_compliance(r, d, &sc, 1e-4 * EI / (L * L), 1e-4 * EI / L, Cf) == 0);
  double e = block_rel_err(C, Cf), a = asymmetry(C);
  double orth = orth_err(d->rot + 9 * r->n_disk);

  CHECK(e < TOL_FD + orth);
  printf(
      "fd (friction %.2f%s): analytic vs central differences %.2e (block-relative; tip "
      "frame orthogonality %.1e), asymmetry %.2e, dx/dfx %.4e m/N\n",
      friction, tip_load ? ", tip load on" : "", e, orth, a, C[0]);
  *asym_out = a;
  tdcr_cosserat_data_destroy(d);
  tdcr_robot_destroy(r);
}

/* symmetry without friction, for n_st RK4 steps per subsegment 1, 2, 4.
 * Continuous tendons (Rucker & Webster): the problem is conservative, the
 * asymmetry is the discretisation's, falling as h^4. Tendons through the
 * disks: the hole force is the partially constrained form (its component
 * along the disk's axis is removed, cosserat_disk.c, as in the PCC model),
 * which is not the gradient of T times the tendon's length, so C is
 * asymmetric by a fixed amount that the steps do not change: a property of
 * the model (with the full hole force T (u_out - u_in) the asymmetry falls
 * as h^4 too: 2.3e-4, 1.4e-5, 8.1e-7, measured with a patched copy). */
static void test_symmetry(int tendons, double as[3]) {
  tdcr_robot* r = cos_fixture(16, 0.004, 0.0, "[0, 8]");
  CHECK(r != NULL);
  if (!r) return;
  scene sc = make_scene(0);
  int steps[3] = {1, 2, 4};
  for (int i = 0; i < 3; i++) {
    tdcr_cosserat_opts o;
    tdcr_cosserat_opts_default(&o);
    o.tol_residual = 1e-14;
    o.steps_per_subsegment = steps[i];
    o.tendons = tendons;
    tdcr_cosserat_data* d = tdcr_cosserat_data_create(r, &o);
    double C[36];
    CHECK(run(r, d, &sc) == 0);
    CHECK(tdcr_cosserat_compliance(r, d, C, NULL) == TDCR_OK);
    as[i] = asymmetry(C);
    printf("symmetry, %s tendons, %d RK4 steps per subsegment: asymmetry %.2e\n",
           tendons == TDCR_COSSERAT_CONTINUOUS ? "continuous" : "discrete", steps[i], as[i]);
    tdcr_cosserat_data_destroy(d);
  }
  tdcr_robot_destroy(r);
}

int main(void) {
  gsl_set_error_handler_off();
  test_cantilever(0);
  test_cantilever(1);
  double a0 = 0.0, a1 = 0.0, a2 = 0.0;
  test_fd(0.0, 0, &a0);
  test_fd(0.1, 0, &a1);
  test_fd(0.0, 1, &a2);
  double ac[3], ad[3];
  test_symmetry(TDCR_COSSERAT_CONTINUOUS, ac);
  test_symmetry(TDCR_COSSERAT_DISCRETE, ad);
  /* conservative: fourth order, halving h divides the asymmetry by ~16
     (measured 17.5, 11.3); 8 leaves room for the pre-asymptotic constant */
  CHECK(ac[1] < ac[0] / 8.0);
  CHECK(ac[2] < ac[1] / 8.0);
  CHECK(ac[2] < 1e-6);
  /* the discrete model's asymmetry is the model's: the same to 5 % at every
     step count, and far above the discretisation's */
  CHECK(fabs(ad[2] - ad[1]) < 0.05 * ad[1] && fabs(ad[1] - ad[0]) < 0.2 * ad[1]);
  CHECK(ad[1] > 100.0 * ac[1]);
  CHECK_NEAR(a0, ad[1], 1e-3 * ad[1]); /* test_fd's frictionless scene is this one */
  /* capstan friction (not conservative) and a dead tip moment (its load
     stiffness is not symmetric) add to it */
  CHECK(a1 > 2.0 * a0);
  CHECK(a2 > 10.0 * a0);
  return check_report("test_cosserat_compliance");
}
