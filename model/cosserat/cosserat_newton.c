/* cosserat_newton.c: Newton's method on the shooting residual, with its
 * forward-sensitivity Jacobian (cosserat_shoot.c), a dense LU (tdcr_math.h)
 * and a backtracking line search on the residual's 2-norm. */
#include <math.h>
#include <string.h>

#include "cosserat_internal.h"
#include "tdcr_math.h"

static double sq(const double* v, int n) {
  double s = 0.0;
  for (int i = 0; i < n; i++) s += v[i] * v[i];
  return s;
}

int cos_newton(const tdcr_robot* r, tdcr_cosserat_data* d, double* z, double* res) {
  cos_work* wk = d->work;
  int N = tdcr_cosserat_n_unknown(r, d);
  *res = (double)INFINITY;
  int fresh = 0; /* f and J are already those of z (an accepted full step) */
  for (int it = 0; it <= d->opts.max_iter; it++) {
    if (!fresh && cos_shoot(r, d, z, wk->f, wk->J)) return 0;
    fresh = 0;
    *res = tdcr_norm_inf(wk->f, N);
    if (*res <= d->opts.tol_residual) return 1;
    if (it == d->opts.max_iter) break;
    d->iterations++;
    if (tdcr_lu_factor(wk->J, N, wk->piv)) return 0;
    for (int i = 0; i < N; i++) wk->dz[i] = -wk->f[i];
    tdcr_lu_solve(wk->J, N, wk->piv, wk->dz);
    double f0 = sq(wk->f, N), t = 1.0;
    int accepted = 0;
    for (int ls = 0; ls < 30; ls++) {
      for (int i = 0; i < N; i++) wk->zt[i] = z[i] + t * wk->dz[i];
      /* the full step is usually taken: evaluate it with its Jacobian, which
         the next iteration then reuses (J's factors are no longer needed) */
      if (cos_shoot(r, d, wk->zt, wk->ft, ls == 0 ? wk->J : NULL) == 0) {
        double f1 = sq(wk->ft, N);
        if (f1 <= (1.0 - 1e-4 * t) * f0 || tdcr_norm_inf(wk->ft, N) <= d->opts.tol_residual) {
          accepted = 1;
          fresh = ls == 0;
          break;
        }
      }
      t *= 0.5;
    }
    if (!accepted) return 0;
    memcpy(z, wk->zt, N * sizeof(double));
    if (fresh) memcpy(wk->f, wk->ft, N * sizeof(double));
  }
  return 0;
}
