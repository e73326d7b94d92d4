/* test_cosserat_rod.c: the Cosserat rod against closed forms: a cantilever
 * (no tendon pulled, weightless disks, the central rod alone) under a tip
 * moment (constant curvature, exact) and a tip force (small-deflection limit
 * F L^3 / (3 EI), and a large deflection against an independent fine
 * integration of the planar elastica). */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include <gsl/gsl_errno.h>

#include "check.h"
#include "cos_fixture.h"
#include "tdcr_cosserat.h"

static tdcr_cosserat_data* rod_data(const tdcr_robot* r, int ext) {
  tdcr_cosserat_opts o;
  tdcr_cosserat_opts_default(&o);
  o.passive_backbones = 0;
  o.shear_extension = ext;
  o.steps_per_subsegment = 8;
  return tdcr_cosserat_data_create(r, &o);
}

static int solve_tip(const tdcr_robot* r, tdcr_cosserat_data* d, const double F[3],
                     const double M[3]) {
  int lock0[1] = {0};
  tdcr_step s = cos_step(1, lock0, 0, 0, 0);
  s.n_load = 1;
  s.load[0].disk = r->n_disk;
  memcpy(s.load[0].force, F, 3 * sizeof(double));
  memcpy(s.load[0].moment, M, 3 * sizeof(double));
  tdcr_cosserat_data_reset(r, d);
  return tdcr_cosserat_solve_step(r, d, &s);
}

/* pure moment about y: constant curvature kappa = M / EI, exact circle */
static void test_tip_moment(const tdcr_robot* r) {
  tdcr_cosserat_data* d = rod_data(r, 0);
  double th = 1.5, kap = th / r->length, M[3] = {0, kap * r->EI_c, 0}, F[3] = {0, 0, 0};
  CHECK(solve_tip(r, d, F, M) == TDCR_OK);
  const double* tip = d->pos + 3 * r->n_disk;
  /* RK4 with 128 steps on a circle: truncation (kappa h)^5 ~ 1e-9 relative */
  CHECK_NEAR(tip[0], (1.0 - cos(th)) / kap, 1e-8);
  CHECK_NEAR(tip[1], 0.0, 1e-12);
  CHECK_NEAR(tip[2], sin(th) / kap, 1e-8);
  /* every disk on the circle */
  for (int j = 0; j <= r->n_disk; j++) {
    double s = j * r->seg_length;
    CHECK_NEAR(d->pos[3 * j], (1.0 - cos(kap * s)) / kap, 1e-8);
  }
  printf("tip moment: tip (%.9f, %.9f) m, exact (%.9f, %.9f), %d iterations\n", tip[0], tip[2],
         (1.0 - cos(th)) / kap, sin(th) / kap, d->iterations);
  tdcr_cosserat_data_destroy(d);
}

/* small tip force: delta = F L^3 / (3 EI); the elastica's first correction
 * is of relative order (F L^2 / EI)^2 = 1e-7 here, so 1e-5 relative is
 * strict */
static void test_tip_force_small(const tdcr_robot* r) {
  tdcr_cosserat_data* d = rod_data(r, 0);
  double L = r->length, a = 3e-4, Fx = a * r->EI_c / (L * L), F[3] = {Fx, 0, 0}, M[3] = {0, 0, 0};
  CHECK(solve_tip(r, d, F, M) == TDCR_OK);
  double delta = Fx * L * L * L / (3.0 * r->EI_c), got = d->pos[3 * r->n_disk];
  CHECK_NEAR(got / delta, 1.0, 1e-5);
  printf("tip force small: %.6e m vs F L^3/(3EI) = %.6e m\n", got, delta);
  tdcr_cosserat_data_destroy(d);
}

/* independent planar elastica: theta'' = -(F/EI) cos(theta), theta(0) = 0,
 * theta'(L) = 0; shooting on theta'(0) by bisection with 20000 RK4 steps */
static void elastica(double F_EI, double L, double* xt, double* zt) {
  double lo = 0.0, hi = F_EI * L * 2.0 + 1.0, k0 = 0.0, x = 0.0, z = 0.0;
  int N = 20000;
  for (int it = 0; it < 200; it++) {
    k0 = 0.5 * (lo + hi);
    double y[4] = {0.0, k0, 0.0, 0.0}, h = L / N; /* theta, theta', x, z */
    for (int i = 0; i < N; i++) {
      double k[4][4], yt[4];
      for (int st = 0; st < 4; st++) {
        const double c = st == 0 ? 0.0 : (st == 3 ? 1.0 : 0.5);
        for (int q = 0; q < 4; q++) yt[q] = y[q] + (st ? c * h * k[st - 1][q] : 0.0);
        k[st][0] = yt[1];
        k[st][1] = -F_EI * cos(yt[0]);
        k[st][2] = sin(yt[0]);
        k[st][3] = cos(yt[0]);
      }
      for (int q = 0; q < 4; q++) y[q] += h / 6.0 * (k[0][q] + 2 * k[1][q] + 2 * k[2][q] + k[3][q]);
    }
    x = y[2];
    z = y[3];
    if (y[1] > 0.0) /* curvature left at the tip: started too curved */
      hi = k0;
    else
      lo = k0;
  }
  *xt = x;
  *zt = z;
}

static void test_tip_force_large(const tdcr_robot* r) {
  tdcr_cosserat_data* d = rod_data(r, 0);
  double L = r->length, a = 2.0, Fx = a * r->EI_c / (L * L), F[3] = {Fx, 0, 0}, M[3] = {0, 0, 0};
  CHECK(solve_tip(r, d, F, M) == TDCR_OK);
  double xe, ze;
  elastica(Fx / r->EI_c, L, &xe, &ze);
  const double* tip = d->pos + 3 * r->n_disk;
  /* both integrations are accurate to ~1e-10 m; 1e-7 m leaves room for the
     shooting tolerance */
  CHECK_NEAR(tip[0], xe, 1e-7);
  CHECK_NEAR(tip[2], ze, 1e-7);
  printf("tip force large (F L^2/EI = 2): tip (%.9f, %.9f), elastica (%.9f, %.9f), %d it\n", tip[0],
         tip[2], xe, ze, d->iterations);
  /* shear and extension change the tip by about F/(GA) L and N/(EA) L:
     below 1e-5 m here, so they are a modelling option, not a correction */
  tdcr_cosserat_data* de = rod_data(r, 1);
  CHECK(solve_tip(r, de, F, M) == TDCR_OK);
  double dx = de->pos[3 * r->n_disk] - tip[0], dz = de->pos[3 * r->n_disk + 2] - tip[2];
  printf("  with shear and extension: tip moves %.3e m\n", sqrt(dx * dx + dz * dz));
  CHECK(sqrt(dx * dx + dz * dz) < 1e-5);
  CHECK(sqrt(dx * dx + dz * dz) > 0.0);
  tdcr_cosserat_data_destroy(de);
  tdcr_cosserat_data_destroy(d);
}

int main(void) {
  gsl_set_error_handler_off();
  tdcr_robot* r = cos_fixture(16, 0.0, 0.0, "[0, 8, 16]");
  CHECK(r != NULL);
  if (!r) return check_report("test_cosserat_rod");
  test_tip_moment(r);
  test_tip_force_small(r);
  test_tip_force_large(r);
  tdcr_robot_destroy(r);
  return check_report("test_cosserat_rod");
}
