/* test_series.c: the short series that replace libm in the residual
 * (model/series.h, the wrap angle of statics.c, the arc coefficients of
 * kinematics.c) against libm's closed forms, inside their ranges and just
 * beyond them (where they fall back to libm).
 *
 * Tolerance 1e-15 relative (4.5 ulp): each series' truncation is below
 * 1e-16 relative by its stated bound, and Estrin's scheme adds a few
 * roundings of at most half an ulp each. A wrong coefficient among those
 * that matter in the range shows up far above that (1/5000 for 1/5040 in
 * the sine costs 2.5e-8 at x = 0.5), and so does a range whose omitted
 * terms exceed it.
 */
#include <math.h>
#include <stdio.h>

#include "check.h"
#include "model_internal.h"
#include "series.h"

#define TOL 1e-15

static void test_sincos_exp(void) {
  double worst_s = 0, worst_c = 0, worst_e = 0;
  for (int i = -2000; i <= 2000; i++) {
    double x = 0.6 * i / 2000.0; /* past SERIES_SINCOS_MAX and SERIES_EXP_MAX */
    double s, c;
    series_sincos(x, &s, &c);
    if (x != 0.0) worst_s = fmax(worst_s, fabs(s - sin(x)) / fabs(sin(x)));
    worst_c = fmax(worst_c, fabs(c - cos(x)) / cos(x));
    worst_e = fmax(worst_e, fabs(series_exp(x) - exp(x)) / exp(x));
  }
  CHECK(worst_s <= TOL);
  CHECK(worst_c <= TOL);
  CHECK(worst_e <= TOL);
  double s, c;
  series_sincos(2.0, &s, &c); /* outside: libm itself */
  CHECK(s == sin(2.0) && c == cos(2.0));
  CHECK(series_exp(3.0) == exp(3.0));
  printf("sincos %.2e %.2e exp %.2e (relative)\n", worst_s, worst_c, worst_e);
}

/* the wrap angle of two unit vectors at angle beta: 2 asin(sigma) with the
   smoothing eta = 1e-8 of statics.c, so beta to within 1e-8 */
static void test_wrap_angle(void) {
  double worst = 0;
  for (int i = 1; i <= 3000; i++) {
    double beta = 1.2 * i / 3000.0; /* half angles to 0.6, past the series' 0.3 */
    double u1[3] = {0, 0, 1}, u2[3] = {sin(beta), 0, cos(beta)};
    double w = model_wrap_angle(u1, u2, NULL, NULL);
    double dx = u1[0] - u2[0], dz = u1[2] - u2[2];
    double eh = 0.5e-8, sg = sqrt(0.25 * (dx * dx + dz * dz) + eh * eh) - eh;
    worst = fmax(worst, fabs(w - 2.0 * asin(sg)) / w);
    /* the smoothing's own bound: sigma = sin(beta/2) - eta/2 to first order */
    if (i % 300 == 0) CHECK_NEAR(w, beta, 1e-8 / cos(0.5 * beta) + 1e-15);
  }
  CHECK(worst <= TOL);
  printf("wrap angle %.2e (relative)\n", worst);
}

/* a subsegment's frame and tip against Rodrigues with libm: rotation by
   t = |k| l about (-ky, kx, 0)/|k|, then the twist eps l about z */
static void test_subsegment(void) {
  double worst = 0;
  for (int i = 0; i <= 400; i++) {
    double t = 1.0 * i / 400.0; /* tt to 1, past ARC_SERIES_MAX = 0.5 */
    double l = 0.015, kap = t / l, phi = 0.7, eps = 3.0 * (i % 7 - 3);
    double k[3] = {kap * cos(phi), kap * sin(phi), eps}, R[9], p[3];
    model_subsegment(R, p, k, l);
    double ax[3] = {-sin(phi), cos(phi), 0}, c = cos(t), s = sin(t);
    double v = 2.0 * sin(0.5 * t) * sin(0.5 * t); /* 1 - cos t without cancellation */
    double Ra[9];
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++) {
        double cross = 0.0; /* [ax]x */
        if (a == 0 && b == 1) cross = -ax[2];
        if (a == 0 && b == 2) cross = ax[1];
        if (a == 1 && b == 0) cross = ax[2];
        if (a == 1 && b == 2) cross = -ax[0];
        if (a == 2 && b == 0) cross = -ax[1];
        if (a == 2 && b == 1) cross = ax[0];
        Ra[3 * a + b] = (a == b ? c : 0.0) + v * ax[a] * ax[b] + s * cross;
      }
    double ce = cos(eps * l), se = sin(eps * l);
    for (int a = 0; a < 3; a++) {
      double r0 = Ra[3 * a] * ce + Ra[3 * a + 1] * se, r1 = -Ra[3 * a] * se + Ra[3 * a + 1] * ce;
      worst = fmax(worst, fmax(fabs(R[3 * a] - r0), fabs(R[3 * a + 1] - r1)));
      worst = fmax(worst, fabs(R[3 * a + 2] - Ra[3 * a + 2]));
    }
    /* tip: ((1 - cos t)/kap (cos phi, sin phi), sin(t)/kap), exact at t = 0 */
    double pe[3] = {t > 0 ? v / kap * cos(phi) : 0, t > 0 ? v / kap * sin(phi) : 0,
                    t > 0 ? s / kap : l};
    for (int a = 0; a < 3; a++) worst = fmax(worst, fabs(p[a] - pe[a]) / l);
  }
  /* entries are O(1), so relative and absolute agree */
  CHECK(worst <= TOL);
  printf("subsegment %.2e\n", worst);
}

int main(void) {
  test_sincos_exp();
  test_wrap_angle();
  test_subsegment();
  return check_report("test_series");
}
