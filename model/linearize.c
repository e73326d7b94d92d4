/* linearize.c: the linearisation of an equilibrium that compliance and
 * planning need: J = dF/dx (residual w.r.t. unknowns), B = dF/dw (residual
 * w.r.t. a wrench at one disk) and P = d(pose of that disk)/dx.
 *
 * B is exact: a force f at the centre of disk i enters the moment row of
 * every subsegment j <= i as -R_{j-1}^T ((O_i - O_{j-1}) x f), a moment m as
 * -R_{j-1}^T m; constraint rows do not see loads. P is exact too: the
 * rigid motion of the disks beyond each subsegment (pose_jacobian); its
 * rotation rows are the base-frame rotation vector of dR R^T.
 */
#include <assert.h>
#include <math.h>
#include <string.h>

#include "model_internal.h"

static void wrench_jacobian(const tdcr_robot* r, const tdcr_data* d, int disk, double* B) {
  int N = tdcr_n_unknown(r, d);
  memset(B, 0, (size_t)N * 6 * sizeof(double));
  const double* Oi = d->pos + 3 * disk;
  for (int j = 1; j <= disk; j++) {
    const double* R = d->rot + 9 * (j - 1);
    const double* O = d->pos + 3 * (j - 1);
    double a[3] = {Oi[0] - O[0], Oi[1] - O[1], Oi[2] - O[2]};
    for (int c = 0; c < 3; c++) {
      double e[3] = {0, 0, 0}, m[3], loc[3];
      e[c] = 1.0;
      model_cross(m, a, e); /* moment of a unit force along c */
      model_mat_tvec(loc, R, m);
      for (int i = 0; i < 3; i++) B[(3 * (j - 1) + i) * 6 + c] = -loc[i];
      model_mat_tvec(loc, R, e); /* unit moment along c */
      for (int i = 0; i < 3; i++) B[(3 * (j - 1) + i) * 6 + 3 + c] = -loc[i];
    }
  }
}

/* Analytic: the rigid motion of the disks beyond each subsegment
 * (tdcr_subsegment_motion). Exact and O(n), where central differences of
 * the forward kinematics were O(h^2) and O(n^2). */
static void pose_jacobian(const tdcr_robot* r, tdcr_data* d, int disk, double* P) {
  int N = tdcr_n_unknown(r, d);
  memset(P, 0, (size_t)6 * N * sizeof(double));
  const double* X = d->pos + 3 * disk;
  for (int c = 1; c <= disk; c++) {
    double w[9], v[9];
    tdcr_subsegment_motion(r, d, c, w, v);
    const double* Oc = d->pos + 3 * c;
    double arm[3] = {X[0] - Oc[0], X[1] - Oc[1], X[2] - Oc[2]};
    for (int a = 0; a < 3; a++) {
      double wx[3];
      model_cross(wx, w + 3 * a, arm);
      int col = 3 * (c - 1) + a;
      for (int i = 0; i < 3; i++) {
        P[i * N + col] = v[3 * a + i] + wx[i];
        P[(3 + i) * N + col] = w[3 * a + i];
      }
    }
  }
}

tdcr_status tdcr_linearize(const tdcr_robot* r, tdcr_data* d, int disk, double* J, double* B,
                           double* P) {
  assert(d->robot == r);
  if (disk < 0 || disk > r->n_disk)
    return model_fail(d, TDCR_EINVAL, "linearize: disk %d out of 0..%d", disk, r->n_disk);
  model_update_portion_map(r, d);
  model_sync_friction(r, d);
  model_refresh_quadrature(d);
  tdcr_forward(r, d);
  model_work* wk = d->work;
  if (J) {
    double* x = wk->x;
    memcpy(x, d->q, 3 * r->n_disk * sizeof(double));
    for (int p = 0; p < d->n_portion; p++)
      memcpy(x + 3 * r->n_disk + 3 * p, d->portion[p].moment, 3 * sizeof(double));
    if (model_jacobian(r, d, x, J))
      return model_fail(d, TDCR_ENUMERIC, "linearize: residual not finite");
  }
  if (B) wrench_jacobian(r, d, disk, B);
  if (P) pose_jacobian(r, d, disk, P);
  return TDCR_OK;
}
