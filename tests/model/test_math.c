/* test_math.c: the numeric kernel of tdcr_math.h (model/lu.c, model/math3.c,
 * model/library.c), public API only.
 *
 * Rotation log: for axis-angle vectors w, R = exp([w]x) is built with
 * Rodrigues' formula in closed form (cos, sin of |w|) and tdcr_rot_log(R)
 * must give w back. Angles span the series region (0, 1e-12 .. 1e-5), the
 * skew-part region, the switch at cos = -0.9, and pi - 1e-3 .. pi - 1e-9
 * down to pi itself, where w and -w are both logs. Tolerance 1e-12 rad:
 * R carries ~1e-16 of rounding; near 0 the skew part is exact to relative
 * round-off and near pi the symmetric part gives the axis to ~1e-16 / (1 -
 * cos), so any error above 1e-12 is a formula error, not rounding (the two
 * old copies disagreed by more than that near pi).
 * LU: a fixed 5x5 system with a zero leading pivot (pivoting needed) against
 * its exact solution; a singular matrix is reported; Hilbert-like growth is
 * well conditioned, so the tolerance is 1e-12 relative.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "check.h"
#include "tdcr_math.h"
#include "tdcr_clock.h"

#define PI 3.14159265358979323846

static void expmap(double R[9], const double w[3]) {
  double th = tdcr_norm3(w);
  double a[3] = {1, 0, 0};
  if (th > 0)
    for (int i = 0; i < 3; i++) a[i] = w[i] / th;
  double c = cos(th), s = sin(th), v = 1.0 - c;
  double M[9] = {c + a[0] * a[0] * v,        a[0] * a[1] * v - a[2] * s, a[0] * a[2] * v + a[1] * s,
                 a[1] * a[0] * v + a[2] * s, c + a[1] * a[1] * v,        a[1] * a[2] * v - a[0] * s,
                 a[2] * a[0] * v - a[1] * s, a[2] * a[1] * v + a[0] * s, c + a[2] * a[2] * v};
  memcpy(R, M, sizeof M);
}

static void test_rot_log(void) {
  const double angles[] = {0.0, 1e-12, 1e-8, 1e-5, 1e-4,      0.3,       1.0,      2.0,
                           2.6, 2.69,  2.7,  3.0,  PI - 1e-3, PI - 1e-6, PI - 1e-9};
  const double axes[][3] = {{1, 0, 0}, {0, 1, 0},    {0, 0, 1},
                            {1, 2, 3}, {-3, 1, 0.5}, {0.2, -0.1, -1}};
  double worst = 0.0;
  for (size_t ia = 0; ia < sizeof axes / sizeof axes[0]; ia++)
    for (size_t k = 0; k < sizeof angles / sizeof angles[0]; k++) {
      double n = tdcr_norm3(axes[ia]), w[3], R[9], got[3];
      for (int i = 0; i < 3; i++) w[i] = angles[k] * axes[ia][i] / n;
      expmap(R, w);
      tdcr_rot_log(got, R);
      for (int i = 0; i < 3; i++) {
        CHECK_NEAR(got[i], w[i], 1e-12);
        worst = fmax(worst, fabs(got[i] - w[i]));
      }
    }
  printf("rot_log: worst error %.2e rad over %zu rotations\n", worst,
         sizeof axes / sizeof axes[0] * sizeof angles / sizeof angles[0]);
  /* exactly pi: either sign is a log; |w| = pi along the axis */
  for (size_t ia = 0; ia < sizeof axes / sizeof axes[0]; ia++) {
    double n = tdcr_norm3(axes[ia]), w[3], R[9], got[3];
    for (int i = 0; i < 3; i++) w[i] = PI * axes[ia][i] / n;
    expmap(R, w);
    tdcr_rot_log(got, R);
    double dot = got[0] * w[0] + got[1] * w[1] + got[2] * w[2];
    CHECK_NEAR(tdcr_norm3(got), PI, 1e-12);
    CHECK_NEAR(fabs(dot), PI * PI, 1e-11);
    double back[9];
    expmap(back, got);
    for (int i = 0; i < 9; i++) CHECK_NEAR(back[i], R[i], 1e-14);
  }
}

static void test_lu(void) {
  /* A x = b with x = (1, -2, 3, -4, 5); A[0][0] = 0 forces a row swap */
  double A[25] = {0, 2, 1, 0, 1, 3, 1, 0, 2, 0, 1, 0, 4, 1, 2, 2, 1, 1, 5, 0, 0, 3, 2, 1, 6};
  const double x[5] = {1, -2, 3, -4, 5};
  double b[5];
  for (int i = 0; i < 5; i++) {
    b[i] = 0;
    for (int j = 0; j < 5; j++) b[i] += A[5 * i + j] * x[j];
  }
  int piv[5];
  CHECK(tdcr_lu_factor(A, 5, piv) == 0);
  CHECK(piv[0] != 0); /* the zero pivot was swapped away */
  tdcr_lu_solve(A, 5, piv, b);
  for (int i = 0; i < 5; i++) CHECK_NEAR(b[i], x[i], 1e-12 * 5);
  /* singular: two equal rows */
  double S[9] = {1, 2, 3, 1, 2, 3, 0, 1, 1};
  int p3[3];
  CHECK(tdcr_lu_factor(S, 3, p3) == -1);
  /* a NaN in the pivot column is reported, not eliminated with */
  double M[4] = {NAN, 1, NAN, 3};
  int p2[2];
  CHECK(tdcr_lu_factor(M, 2, p2) == -1);
}

static void test_norms_and_messages(void) {
  const double v[4] = {3, -4, 0, 1};
  CHECK_NEAR(tdcr_norm3(v), 5.0, 1e-15);
  CHECK_NEAR(tdcr_norm_inf(v, 4), 4.0, 0.0);
  CHECK(tdcr_norm_inf(v, 0) == 0.0);
  const double bad[3] = {1, NAN, 2};
  CHECK(isinf(tdcr_norm_inf(bad, 3))); /* so that `norm < tol` fails */
  char err[16];
  CHECK(tdcr_errf(TDCR_EPARSE, err, sizeof err, "%s:%d", "file.yaml", 12) == TDCR_EPARSE);
  CHECK(strcmp(err, "file.yaml:12") == 0);
  CHECK(tdcr_errf(TDCR_EINVAL, NULL, 0, "ignored") == TDCR_EINVAL);
  double t0 = tdcr_clock_s(), t1 = tdcr_clock_s();
  CHECK(t1 >= t0); /* monotonic */
}

int main(void) {
  tdcr_gsl_error_handler_off();
  test_rot_log();
  test_lu();
  test_norms_and_messages();
  return check_report("test_math");
}
