/* arc_point.c: points of the backbone curve inside a subsegment, for
 * drawing and anything else that needs the model's curve between disks.
 *
 * The curve of subsegment j is the model's own: eqs. (3)-(4) with twist,
 * evaluated at an arc length s in [0, l/n] from disk j-1's frame, so a
 * drawing made from these points is the curve the equilibrium describes,
 * not a polyline of disk centres. At s = l/n the point and frame are disk
 * j's (the same product model_forward takes).
 */
#include <string.h>

#include "model_internal.h"

void tdcr_arc_local(const double k[3], double s, double p[3], double R[9]) {
  double Rs[9];
  model_subsegment(Rs, p, k, s);
  if (R) memcpy(R, Rs, sizeof Rs);
}

void tdcr_arc_point(const tdcr_robot* r, const double* q, const double* pos, const double* rot,
                    int j, double s, double p[3], double R[9]) {
  double Rs[9], ps[3], dp[3];
  (void)r;
  model_subsegment(Rs, ps, q + 3 * (j - 1), s);
  const double* Rp = rot + 9 * (j - 1);
  model_mat_vec(dp, Rp, ps);
  for (int i = 0; i < 3; i++) p[i] = pos[3 * (j - 1) + i] + dp[i];
  if (R) model_mat_mul(R, Rp, Rs);
}
