/* math3.c: rotation helpers that are too big to inline (the small vector
 * helpers are static inline in model_internal.h). */
#include <math.h>

#include "model_internal.h"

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
