/* test_jacobian.c: the analytic Jacobian (jacobian.c) against central
 * differences of the residual, at random locked and unlocked states, with
 * friction (loading and unloading), gravity, external loads, a tendon ending
 * mid-robot, and both backbone-length methods.
 *
 * Tolerance: central differences with h = 1e-5 (1/m or N*m) have truncation
 * error ~h^2 |f'''| / 6 ~ 1e-12 and rounding ~eps |f| / h ~ 1e-12 for
 * residual entries ~1e-2 N*m, so entries must agree to 1e-8 of the largest
 * entry (~3.5e-3 N*m, i.e. EI) plus 1e-6 relative; any missing physical term
 * (gravity ~ m g l ~ 1e-4, friction ~ mu T r ~ 1e-4 relative) is far above. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "model_internal.h"
#include "robot_fixture.h"

static void compare(const tdcr_robot* r, tdcr_data* d, const char* tag) {
  int N = tdcr_n_unknown(r, d), n3 = 3 * r->n_disk;
  double* x = calloc(N, sizeof(double));
  double* J = calloc((size_t)N * N, sizeof(double));
  double* fp = calloc(N, sizeof(double));
  double* fm = calloc(N, sizeof(double));
  memcpy(x, d->q, n3 * sizeof(double));
  for (int p = 0; p < d->n_portion; p++)
    memcpy(x + n3 + 3 * p, d->portion[p].moment, 3 * sizeof(double));
  d->opts.jacobian = TDCR_JAC_ANALYTIC;
  CHECK(tdcr_linearize(r, d, r->n_disk, J, NULL, NULL) == TDCR_OK);
  double scale = 0.0, worst = 0.0;
  for (int i = 0; i < N * N; i++) scale = fmax(scale, fabs(J[i]));
  for (int c = 0; c < N; c++) {
    double h = 1e-5, xc = x[c];
    x[c] = xc + h;
    CHECK(tdcr_residual(r, d, x, fp) == TDCR_OK);
    x[c] = xc - h;
    CHECK(tdcr_residual(r, d, x, fm) == TDCR_OK);
    x[c] = xc;
    for (int i = 0; i < N; i++) {
      double fd = (fp[i] - fm[i]) / (2 * h), an = J[i * N + c];
      double err = fabs(fd - an), tol = 1e-8 * scale + 1e-6 * fabs(fd);
      if (err > worst) worst = err;
      if (err > tol) {
        fprintf(stderr, "%s: J[%d][%d] analytic %.12g fd %.12g\n", tag, i, c, an, fd);
        CHECK(err <= tol);
        i = N;
        c = N;
      }
    }
  }
  printf("%-28s N=%3d max |J_an - J_fd| = %.2e (largest entry %.2e)\n", tag, N, worst, scale);
  free(x);
  free(J);
  free(fp);
  free(fm);
}

/* The planar model's columns J S (model_jacobian_planar) against the full
 * analytic Jacobian times S, at the equilibrium of a planar scene about the
 * plane at angle alpha (same arithmetic up to reassociation: 1e-12 of the
 * largest entry). */
static void compare_planar(const tdcr_robot* r, tdcr_data* d, double alpha, const char* tag) {
  int N = tdcr_n_unknown(r, d), n = r->n_disk, n3 = 3 * n;
  double* x = calloc(N, sizeof(double));
  double* J = calloc((size_t)N * N, sizeof(double));
  double* P = calloc((size_t)N * N, sizeof(double));
  memcpy(x, d->q, n3 * sizeof(double));
  for (int p = 0; p < d->n_portion; p++)
    memcpy(x + n3 + 3 * p, d->portion[p].moment, 3 * sizeof(double));
  CHECK(tdcr_linearize(r, d, r->n_disk, J, NULL, NULL) == TDCR_OK);
  CHECK(model_residual(r, d, x, P) == 0); /* frames of x for the planar fill */
  CHECK(model_jacobian_planar(r, d, x, alpha, P) == 0);
  double ca = cos(alpha), sa = sin(alpha), scale = 0.0, worst = 0.0;
  for (int i = 0; i < N * N; i++) scale = fmax(scale, fabs(J[i]));
  for (int c = 0; c < n + d->n_portion; c++) {
    int col = c < n ? 3 * c : n3 + 3 * (c - n);
    double u = c < n ? ca : -sa, v = c < n ? sa : ca; /* S's two entries */
    for (int i = 0; i < N; i++)
      worst = fmax(worst, fabs(P[i * N + col] - (u * J[i * N + col] + v * J[i * N + col + 1])));
  }
  printf("%-28s N=%3d max |J S planar - J S| = %.2e (largest entry %.2e)\n", tag, N, worst, scale);
  CHECK(worst <= 1e-12 * scale);
  free(x);
  free(J);
  free(P);
}

static void perturb(const tdcr_robot* r, tdcr_data* d, double amp, unsigned seed) {
  srand(seed);
  for (int i = 0; i < 3 * r->n_disk; i++) d->q[i] += amp * (2.0 * rand() / RAND_MAX - 1.0);
  for (int p = 0; p < d->n_portion; p++)
    for (int c = 0; c < 3; c++) d->portion[p].moment[c] += 1e-3 * (2.0 * rand() / RAND_MAX - 1.0);
}

int main(void) {
  gsl_set_error_handler_off();
  tdcr_robot* r = fixture_robot(16, 0.002, 0.2, "[0, 4, 8, 12, 16]");
  if (!r) return 1;
  tdcr_data* d = tdcr_data_create(r);
  int l0[1] = {0}, l2[3] = {0, 8, 16}, l3[4] = {0, 4, 12, 16};
  tdcr_step s = fixture_step(1, l0, 0.0, 1.5, 0.0); /* planar at 120 deg, gravity along z */
  s.gravity[2] = -9.81;
  CHECK(tdcr_solve_step(r, d, &s) == TDCR_OK);
  compare_planar(r, d, 2.0 * 3.14159265358979323846 / 3.0, "planar, unlocked");
  s = fixture_step(2, l2, 0.0, 2.5, 0.0); /* locks 0 and 8 */
  s.gravity[2] = -9.81;
  CHECK(tdcr_solve_step(r, d, &s) == TDCR_OK);
  compare_planar(r, d, 2.0 * 3.14159265358979323846 / 3.0, "planar, portion 0-8");
  tdcr_data_reset(r, d);
  s = fixture_step(1, l0, 1.5, 0.4, 0.0);
  s.gravity[0] = -9.81;
  CHECK(tdcr_solve_step(r, d, &s) == TDCR_OK);
  compare(r, d, "unlocked, gravity, friction");
  perturb(r, d, 3.0, 1);
  compare(r, d, "unlocked random");
  d->fric_dir[1] = -1;
  compare(r, d, "unloading tendon 2");
  d->n_load = 2;
  d->load[0] = (tdcr_load){10, {0.1, -0.05, 0.02}, {0.003, 0.0, 0.01}};
  d->load[1] = (tdcr_load){16, {0.0, 0.02, -0.03}, {0.0, -0.002, 0.0}};
  compare(r, d, "external loads");
  s = fixture_step(3, l2, 0.5, 2.0, 0.3);
  CHECK(tdcr_solve_step(r, d, &s) == TDCR_OK);
  compare(r, d, "two locked portions");
  perturb(r, d, 5.0, 2);
  compare(r, d, "locked random");
  d->opts.length_method = TDCR_LENGTH_CHORD;
  compare(r, d, "chord lengths");
  d->opts.length_method = TDCR_LENGTH_QUADRATURE;
  s = fixture_step(4, l3, 0.5, 0.0, 2.0);
  CHECK(tdcr_solve_step(r, d, &s) == TDCR_OK);
  compare(r, d, "three locked portions");
  r->formulation = TDCR_FORM_BASE_CUT; /* the option: eqs. (10), (14) at the base cut */
  compare(r, d, "base-cut, three portions");
  perturb(r, d, 5.0, 4);
  compare(r, d, "base-cut, locked random");
  r->formulation = TDCR_FORM_PAPER;
  r->lock_model = TDCR_LOCK_ELASTIC; /* the option: locked rods as springs */
  r->clamp_stiffness = 2e5;
  r->torsion_rigidity = 1e-3;
  compare(r, d, "elastic, three portions");
  perturb(r, d, 5.0, 5);
  compare(r, d, "elastic, locked random");
  r->formulation = TDCR_FORM_BASE_CUT;
  compare(r, d, "elastic base-cut, random");
  r->formulation = TDCR_FORM_PAPER;
  tdcr_data_reset(r, d);
  s = fixture_step(1, l0, 0.0, 1.5, 0.0);
  CHECK(tdcr_solve_step(r, d, &s) == TDCR_OK);
  s = fixture_step(2, l2, 0.0, 2.5, 0.0);
  CHECK(tdcr_solve_step(r, d, &s) == TDCR_OK);
  compare_planar(r, d, 2.0 * 3.14159265358979323846 / 3.0, "planar elastic, portion 0-8");
  r->lock_model = TDCR_LOCK_RIGID;
  r->clamp_stiffness = r->torsion_rigidity = 0.0;
  tdcr_data_destroy(d);
  /* a tendon ending at disk 9 (multi-segment routing) */
  tdcr_robot* r2 = tdcr_robot_copy(r);
  r2->tendon_end[1] = 9;
  d = tdcr_data_create(r2);
  s = fixture_step(1, l0, 1.0, 2.0, 0.5);
  s.gravity[1] = 9.81;
  CHECK(tdcr_solve_step(r2, d, &s) == TDCR_OK);
  perturb(r2, d, 2.0, 3);
  compare(r2, d, "tendon 2 ends at disk 9");
  tdcr_data_destroy(d);
  tdcr_robot_destroy(r2);
  tdcr_robot_destroy(r);
  return check_report("test_jacobian");
}
