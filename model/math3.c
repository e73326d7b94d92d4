/* math3.c: 3-vector and 3x3 (row-major) helpers, output first (as MuJoCo's
 * mju_ functions). */
#include <math.h>

#include "model_internal.h"

void model_cross(double res[3], const double a[3], const double b[3]) {
  double x = a[1] * b[2] - a[2] * b[1];
  double y = a[2] * b[0] - a[0] * b[2];
  double z = a[0] * b[1] - a[1] * b[0];
  res[0] = x;
  res[1] = y;
  res[2] = z;
}

void model_mat_vec(double res[3], const double R[9], const double v[3]) {
  double x = R[0] * v[0] + R[1] * v[1] + R[2] * v[2];
  double y = R[3] * v[0] + R[4] * v[1] + R[5] * v[2];
  double z = R[6] * v[0] + R[7] * v[1] + R[8] * v[2];
  res[0] = x;
  res[1] = y;
  res[2] = z;
}

void model_mat_tvec(double res[3], const double R[9], const double v[3]) {
  double x = R[0] * v[0] + R[3] * v[1] + R[6] * v[2];
  double y = R[1] * v[0] + R[4] * v[1] + R[7] * v[2];
  double z = R[2] * v[0] + R[5] * v[1] + R[8] * v[2];
  res[0] = x;
  res[1] = y;
  res[2] = z;
}

void model_mat_mul(double res[9], const double A[9], const double B[9]) {
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      res[3 * i + j] = A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j] + A[3 * i + 2] * B[6 + j];
}

/* Log map. Uses the skew part away from pi and the symmetric part near pi,
 * where the skew part vanishes. */
void model_rot_log(double res[3], const double R[9]) {
  double v[3] = {0.5 * (R[7] - R[5]), 0.5 * (R[2] - R[6]), 0.5 * (R[3] - R[1])};
  double s = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  double c = 0.5 * (R[0] + R[4] + R[8] - 1.0);
  double th = atan2(s, c);
  if (c > -0.99) {
    double f = s < 1e-8 ? 1.0 + th * th / 6.0 : th / s;
    for (int i = 0; i < 3; i++) res[i] = f * v[i];
    return;
  }
  /* near pi: axis from the diagonal of (R + I)/2 = a a^T */
  double a[3];
  for (int i = 0; i < 3; i++) {
    double t = (R[4 * i] - c) / (1.0 - c);
    a[i] = sqrt(t > 0.0 ? t : 0.0);
  }
  int m = (a[0] >= a[1] && a[0] >= a[2]) ? 0 : (a[1] >= a[2] ? 1 : 2);
  for (int i = 0; i < 3; i++)
    if (i != m) a[i] = 0.5 * (R[3 * m + i] + R[3 * i + m]) / ((1.0 - c) * a[m]);
  if (a[0] * v[0] + a[1] * v[1] + a[2] * v[2] < 0.0)
    for (int i = 0; i < 3; i++) a[i] = -a[i];
  for (int i = 0; i < 3; i++) res[i] = th * a[i];
}
