/* cosserat_compliance.c: the tip compliance matrix of a Cosserat
 * equilibrium, by the implicit function theorem on the shooting.
 *
 * At an equilibrium the shooting residual R(z, w) = 0 (z: base wrench and
 * the portions' multipliers, w: a small extra wrench on the tip disk, base
 * frame, force at the disk's centre). A change dw moves the unknowns by
 * dz = -J^-1 B dw (J = dR/dz, the shooting's exact forward-sensitivity
 * Jacobian; B = dR/dw) and the tip pose by P dz (P: the tip centre's and
 * the tip frame's sensitivities, which the same pass carries), so
 *   C = -P J^-1 B.
 * The extra wrench enters only the tip balance: R_tip = -(w_b - R_n^T D_n)
 * scaled (force times the length L, moment), D_n the tip disk's load, so B
 * is blockdiag(L R_n^T, R_n^T) in the tip rows and 0 in the constraint
 * rows; the pose of the tip disk does not depend on w at fixed z. Tensions
 * (at the base), friction directions and the portions' held values are part
 * of R and stay fixed, as for the PCC model (tdcr_stiffness.h). Rotation:
 * the rotation vector omega of dR_n R_n^T = [omega]x, base frame.
 */
#include <float.h>
#include <math.h>
#include <string.h>

#include "cosserat_internal.h"
#include "tdcr_math.h"

/* the PCC floor's deterministic rounding probe (stiffness/compliance.c):
 * each entry times 1 +- rel in a fixed pattern */
static void probe(double* A, size_t n, double rel) {
  for (size_t i = 0; i < n; i++) A[i] *= 1.0 + (((i * 2654435761u) >> 7) & 1u ? rel : -rel);
}

/* C from one shooting pass at d->z; rel > 0 perturbs J and B first */
static tdcr_status compliance(const tdcr_robot* r, tdcr_cosserat_data* d, double rel,
                              double C[36]) {
  cos_work* wk = d->work;
  int n = r->n_disk, N = tdcr_cosserat_n_unknown(r, d);
  long n_eval = wk->n_eval;
  cos_update_portion_map(r, d);
  int bad = cos_shoot(r, d, d->z, wk->f, wk->J);
  wk->n_eval = n_eval; /* the solve's count stays the solve's */
  if (bad) return cos_fail(d, TDCR_ENUMERIC, "compliance: the shooting failed at the equilibrium");
  const double* Rn = d->rot + 9 * n;
  double L = r->length;
  double B[6 * COS_MAX_Z], P[6 * COS_MAX_Z];
  memset(B, 0, (size_t)N * 6 * sizeof(double));
  for (int a = 0; a < 3; a++)
    for (int i = 0; i < 3; i++) {
      B[a * 6 + i] = L * Rn[3 * i + a];       /* force rows: L R_n^T */
      B[(3 + a) * 6 + 3 + i] = Rn[3 * i + a]; /* moment rows: R_n^T */
    }
  for (int c = 0; c < N; c++) {
    const double* dP = wk->dP + 3 * (n * (size_t)N + c);
    const double* dR = wk->dR + 9 * (n * (size_t)N + c);
    double W[9]; /* dR R^T */
    for (int a = 0; a < 3; a++)
      for (int b = 0; b < 3; b++)
        W[3 * a + b] =
            dR[3 * a] * Rn[3 * b] + dR[3 * a + 1] * Rn[3 * b + 1] + dR[3 * a + 2] * Rn[3 * b + 2];
    for (int i = 0; i < 3; i++) P[i * N + c] = dP[i];
    P[3 * N + c] = 0.5 * (W[7] - W[5]);
    P[4 * N + c] = 0.5 * (W[2] - W[6]);
    P[5 * N + c] = 0.5 * (W[3] - W[1]);
  }
  if (rel > 0.0) {
    probe(wk->J, (size_t)N * (size_t)N, rel);
    probe(B, (size_t)N * 6, rel);
  }
  if (tdcr_lu_factor(wk->J, N, wk->piv) != 0)
    return cos_fail(d, TDCR_ENUMERIC, "compliance: the shooting Jacobian is singular");
  for (int c = 0; c < 6; c++) {
    for (int i = 0; i < N; i++) wk->dz[i] = B[6 * i + c];
    tdcr_lu_solve(wk->J, N, wk->piv, wk->dz);
    for (int i = 0; i < 6; i++) {
      double s = 0.0;
      for (int k = 0; k < N; k++) s += P[i * N + k] * wk->dz[k];
      C[6 * i + c] = -s;
      if (!isfinite(C[6 * i + c]))
        return cos_fail(d, TDCR_ENUMERIC, "compliance: C[%d][%d] is not finite", i, c);
    }
  }
  return TDCR_OK;
}

tdcr_status tdcr_cosserat_compliance(const tdcr_robot* r, tdcr_cosserat_data* d, double C[36],
                                     double dC[36]) {
  if (!r || !d || !C || d->robot != r)
    return d ? cos_fail(d, TDCR_EINVAL, "compliance: data made from another robot") : TDCR_EINVAL;
  if (!d->has_equilibrium || !d->converged)
    return cos_fail(d, TDCR_EINVAL, "compliance: the data holds no converged equilibrium");
  tdcr_status st = compliance(r, d, 0.0, C);
  if (st || !dC) return st;
  double Cp[36];
  int N = tdcr_cosserat_n_unknown(r, d);
  if ((st = compliance(r, d, (double)N * DBL_EPSILON, Cp))) return st;
  for (int i = 0; i < 36; i++) dC[i] = Cp[i] - C[i];
  return TDCR_OK;
}
