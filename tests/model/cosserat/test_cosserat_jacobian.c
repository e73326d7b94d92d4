/* test_cosserat_jacobian.c: the shooting's forward-sensitivity Jacobian
 * against central finite differences of the shooting residual, with tendons
 * through the disks (friction, gravity, a tip load) and continuous tendons,
 * with and without a locked portion, and with shear and extension. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "cos_fixture.h"
#include "tdcr_cosserat.h"

/* max |J - J_fd| / (max |J| of the column + 1e-3 max |J|): central
 * differences with h = 1e-6 relative have truncation ~1e-10 and round-off
 * ~1e-9 relative, so 1e-6 fails any wrong term and passes a right one */
static double fd_check(const tdcr_robot* r, tdcr_cosserat_data* d, const double* z0) {
  int N = tdcr_cosserat_n_unknown(r, d);
  double z[64], f[64], fp[64], fm[64], J[64 * 64], worst = 0.0, jmax = 0.0;
  memcpy(z, z0, N * sizeof(double));
  CHECK(tdcr_cosserat_shoot(r, d, z, f, J) == TDCR_OK);
  for (int i = 0; i < N * N; i++) jmax = fmax(jmax, fabs(J[i]));
  for (int c = 0; c < N; c++) {
    double h = 1e-6 * (fabs(z[c]) + (c < 3 ? 1.0 : 0.1));
    z[c] = z0[c] + h;
    CHECK(tdcr_cosserat_shoot(r, d, z, fp, NULL) == TDCR_OK);
    z[c] = z0[c] - h;
    CHECK(tdcr_cosserat_shoot(r, d, z, fm, NULL) == TDCR_OK);
    z[c] = z0[c];
    double cmax = 0.0;
    for (int i = 0; i < N; i++) cmax = fmax(cmax, fabs(J[i * N + c]));
    for (int i = 0; i < N; i++) {
      double fd = (fp[i] - fm[i]) / (2 * h);
      double e = fabs(fd - J[i * N + c]) / (cmax + 1e-3 * jmax);
      if (e > worst) worst = e;
      if (getenv("COS_DBG") && e > 1e-7)
        printf("  row %d col %d: J %.9e fd %.9e (h %.1e)\n", i, c, J[i * N + c], fd, h);
    }
  }
  return worst;
}

static void run(int tendons, int ext, double friction) {
  tdcr_robot* r = cos_fixture(8, 2e-3, friction, "[0, 4, 8]");
  CHECK(r != NULL);
  if (!r) return;
  tdcr_cosserat_opts o;
  tdcr_cosserat_opts_default(&o);
  o.tendons = tendons;
  o.shear_extension = ext;
  tdcr_cosserat_data* d = tdcr_cosserat_data_create(r, &o);
  int l0[1] = {0}, l2[2] = {0, 4};
  tdcr_step s1 = cos_step(1, l0, 2.0, 0.5, 0.0);
  s1.gravity[0] = 3.0;
  s1.gravity[2] = -9.81;
  CHECK(tdcr_cosserat_solve_step(r, d, &s1) == TDCR_OK);
  double z[64];
  /* off the equilibrium, so that every term is exercised */
  memcpy(z, d->z, 6 * sizeof(double));
  for (int i = 0; i < 6; i++) z[i] *= 1.05;
  double e1 = fd_check(r, d, z);
  tdcr_step s2 = cos_step(2, l2, 0.3, 0.0, 2.5);
  s2.gravity[2] = -9.81;
  s2.n_load = 1;
  s2.load[0].disk = 8;
  s2.load[0].force[1] = 0.05;
  s2.load[0].moment[2] = 0.002;
  CHECK(tdcr_cosserat_solve_step(r, d, &s2) == TDCR_OK);
  int N = tdcr_cosserat_n_unknown(r, d);
  memcpy(z, d->z, N * sizeof(double));
  for (int i = 0; i < N; i++) z[i] = z[i] * 1.03 + (i >= 6 ? 1e-3 : 0.0);
  double e2 = fd_check(r, d, z);
  printf(
      "tendons %s, shear/extension %d, friction %.1f: worst relative FD error %.2e unlocked, "
      "%.2e locked (%d unknowns)\n",
      tendons == TDCR_COSSERAT_DISCRETE ? "discrete" : "continuous", ext, friction, e1, e2, N);
  CHECK(e1 < 1e-6);
  CHECK(e2 < 1e-6);
  tdcr_cosserat_data_destroy(d);
  tdcr_robot_destroy(r);
}

int main(void) {
  gsl_set_error_handler_off();
  run(TDCR_COSSERAT_DISCRETE, 0, 0.1);
  run(TDCR_COSSERAT_DISCRETE, 1, 0.1);
  run(TDCR_COSSERAT_DISCRETE, 0, 0.0);
  run(TDCR_COSSERAT_CONTINUOUS, 0, 0.0);
  run(TDCR_COSSERAT_CONTINUOUS, 1, 0.0);
  return check_report("test_cosserat_jacobian");
}
