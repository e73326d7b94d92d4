/* math3.c: the rotation log map, the base rotation of measured data and the norms of tdcr_math.h
 * (the small vector helpers are static inline in model_internal.h). */
#include <math.h>

#include "model_internal.h"
#include "tdcr_math.h"

/* Away from pi: w = theta / sin(theta) * skew(R), with the series of
 * theta / sin(theta) where sin(theta) is tiny. Near pi the skew part
 * vanishes and loses relative accuracy, so the axis comes from the
 * symmetric part: (R + R^T) / 2 - cos(theta) I = (1 - cos(theta)) a a^T,
 * whose largest column is the best-conditioned multiple of a; the skew
 * part then only gives the sign. */
void tdcr_rot_log(double w[3], const double R[9]) {
  double v[3] = {0.5 * (R[7] - R[5]), 0.5 * (R[2] - R[6]), 0.5 * (R[3] - R[1])};
  double s = tdcr_norm3(v);
  double c = 0.5 * (R[0] + R[4] + R[8] - 1.0);
  double th = atan2(s, c);
  if (c > -0.9) {
    /* series: theta/sin(theta) = 1 + theta^2/6 + 7 theta^4/360 + ..., exact
     * to round-off below 1e-4 rad (the next term is 3e-18) */
    double f = s < 1e-4 ? 1.0 + th * th / 6.0 : th / s;
    for (int i = 0; i < 3; i++) w[i] = f * v[i];
    return;
  }
  int k = 0;
  for (int i = 1; i < 3; i++)
    if (R[4 * i] > R[4 * k]) k = i;
  double a[3];
  for (int i = 0; i < 3; i++) a[i] = 0.5 * (R[3 * i + k] + R[3 * k + i]) - (i == k ? c : 0.0);
  double nrm = tdcr_norm3(a);
  double sg = (a[0] * v[0] + a[1] * v[1] + a[2] * v[2]) < 0.0 ? -1.0 : 1.0;
  for (int i = 0; i < 3; i++) w[i] = sg * th * a[i] / nrm;
}

double tdcr_norm3(const double v[3]) {
  return sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
}

double tdcr_norm_inf(const double* v, int n) {
  double m = 0.0;
  for (int i = 0; i < n; i++) {
    if (!isfinite(v[i])) return (double)INFINITY; /* so that `norm < tol` fails */
    if (fabs(v[i]) > m) m = fabs(v[i]);
  }
  return m;
}

void tdcr_base_rotation_matrix(const double rot[3], double R[9]) {
  double ca = cos(rot[0]), sa = sin(rot[0]), cb = cos(rot[1]), sb = sin(rot[1]);
  double cg = cos(rot[2]), sg = sin(rot[2]);
  R[0] = cg * cb;
  R[1] = cg * sb * sa - sg * ca;
  R[2] = cg * sb * ca + sg * sa;
  R[3] = sg * cb;
  R[4] = sg * sb * sa + cg * ca;
  R[5] = sg * sb * ca - cg * sa;
  R[6] = -sb;
  R[7] = cb * sa;
  R[8] = cb * ca;
}
