/* calib_fit.c: the two fits of the calibration on the scaled parameter
 * vector (E / E_start, angles in degrees, friction, pretension in N).
 *
 * Nelder-Mead (NLopt LN_NELDERMEAD, as the paper's fminsearch) minimises
 * the mean distance within the bounds. Levenberg-Marquardt (GSL's
 * gsl_multifit_nlinear, trust region with the LM step) minimises the sum of
 * squared position differences; its Jacobian is by central differences of
 * the residual vector with a step far above the solves' noise (a solve
 * converges to 1e-10 N*m, i.e. about 1e-9 m at the tip), and the bounds are
 * kept by evaluating at the nearest point inside them. Its covariance
 * (J^T J)^-1 scaled by the residual variance gives each parameter's
 * standard error.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <nlopt.h>

#include "calibrate_internal.h"

#define FD_STEP 1e-5 /* scaled units: 1e-5 of E, 1e-5 deg, ... */

/* ------------------------------------------------------------ Nelder-Mead */

static double nm_objective(unsigned n, const double* x, double* grad, void* user) {
  cal_ctx* c = user;
  (void)n;
  (void)grad; /* derivative-free */
  double f = cal_objective(c, x);
  if (!c->fatal && !c->stop) return f;
  nlopt_force_stop((nlopt_opt)c->nlopt); /* the status is c->fatal, not NLOPT_FORCED_STOP */
  return (double)HUGE_VAL;
}

static const char* nlopt_reason(nlopt_result r) {
  switch (r) {
    case NLOPT_XTOL_REACHED:
      return "xtol";
    case NLOPT_FTOL_REACHED:
      return "ftol";
    case NLOPT_MAXEVAL_REACHED:
      return "max_eval";
    case NLOPT_STOPVAL_REACHED:
      return "stopval";
    case NLOPT_FORCED_STOP:
      return "forced_stop";
    case NLOPT_SUCCESS:
      return "success";
    default:
      return "failure";
  }
}

tdcr_status cal_fit_neldermead(cal_ctx* c, double* x, tdcr_calib_result* res, char* err,
                               size_t err_sz) {
  nlopt_opt opt = nlopt_create(NLOPT_LN_NELDERMEAD, (unsigned)c->n_x);
  if (!opt)
    return tdcr_errf(TDCR_EINVAL, err, err_sz, "calibrate: NLopt could not be set up"), TDCR_ENOMEM;
  double f = 0.0;
  nlopt_result r = NLOPT_FAILURE;
  if (nlopt_set_lower_bounds(opt, c->lo) < 0 || nlopt_set_upper_bounds(opt, c->hi) < 0 ||
      nlopt_set_initial_step(opt, c->step) < 0 || nlopt_set_xtol_abs1(opt, c->o->xtol) < 0 ||
      nlopt_set_ftol_abs(opt, c->o->ftol) < 0 || nlopt_set_maxeval(opt, c->o->max_eval) < 0 ||
      nlopt_set_min_objective(opt, nm_objective, c) < 0) {
    nlopt_destroy(opt);
    return tdcr_errf(TDCR_EINVAL, err, err_sz, "calibrate: NLopt rejected the options");
  }
  c->nlopt = opt;
  r = nlopt_optimize(opt, x, &f);
  c->nlopt = NULL;
  nlopt_destroy(opt);
  res->nlopt_result = (int)r;
  res->stopped = c->stop ? "progress" : nlopt_reason(r);
  if (c->fatal)
    return tdcr_errf(TDCR_EINVAL, err, err_sz, "calibrate: %s", tdcr_status_str(c->fatal)),
           c->fatal;
  return TDCR_OK;
}

/* ------------------------------------------------------------ Levenberg-Marquardt */

typedef struct lm_user {
  cal_ctx* c;
  double xin[TDCR_CAL_MAX_PARAMS];
  double* f2; /* central difference scratch (n residuals) */
} lm_user;

/* x clamped into the bounds */
static void clamp(const cal_ctx* c, const double* x, double* out) {
  for (int j = 0; j < c->n_x; j++) out[j] = fmin(fmax(x[j], c->lo[j]), c->hi[j]);
}

static int lm_f(const gsl_vector* x, void* p, gsl_vector* f) {
  lm_user* u = p;
  clamp(u->c, x->data, u->xin);
  if (cal_residuals(u->c, u->xin, f->data) < 0 || u->c->stop) return GSL_EBADFUNC;
  return GSL_SUCCESS;
}

static int lm_df(const gsl_vector* x, void* p, gsl_matrix* J) {
  lm_user* u = p;
  cal_ctx* c = u->c;
  int n = (int)J->size1;
  double xp[TDCR_CAL_MAX_PARAMS];
  for (int j = 0; j < c->n_x; j++) {
    clamp(c, x->data, xp);
    double x0 = xp[j];
    double hp = fmin(FD_STEP, c->hi[j] - x0), hm = fmin(FD_STEP, x0 - c->lo[j]);
    if (hp + hm <= 0.0) return GSL_EBADFUNC;
    xp[j] = x0 + hp;
    gsl_vector_view col = gsl_matrix_column(J, (size_t)j);
    if (cal_residuals(c, xp, u->f2) < 0) return GSL_EBADFUNC;
    for (int i = 0; i < n; i++) gsl_vector_set(&col.vector, (size_t)i, u->f2[i]);
    xp[j] = x0 - hm;
    if (cal_residuals(c, xp, u->f2) < 0) return GSL_EBADFUNC;
    for (int i = 0; i < n; i++)
      gsl_vector_set(&col.vector, (size_t)i,
                     (gsl_vector_get(&col.vector, (size_t)i) - u->f2[i]) / (hp + hm));
  }
  return c->stop ? GSL_EBADFUNC : GSL_SUCCESS;
}

/* standard errors (SI) from the covariance at the solution */
static void lm_errors(const cal_ctx* c, gsl_multifit_nlinear_workspace* w, int n,
                      tdcr_calib_result* res) {
  int p = c->n_x;
  gsl_matrix* cov = gsl_matrix_alloc((size_t)p, (size_t)p);
  gsl_matrix* J = gsl_multifit_nlinear_jac(w);
  gsl_vector* f = gsl_multifit_nlinear_residual(w);
  double chi2 = 0.0;
  for (int j = 0; j < p; j++) res->param[j].std_error = (double)NAN;
  if (!cov) return;
  gsl_blas_ddot(f, f, &chi2);
  if (n > p && gsl_multifit_nlinear_covar(J, 0.0, cov) == GSL_SUCCESS)
    for (int j = 0; j < p; j++)
      res->param[j].std_error =
          c->scale[j] * sqrt(gsl_matrix_get(cov, (size_t)j, (size_t)j) * chi2 / (double)(n - p));
  gsl_matrix_free(cov);
}

tdcr_status cal_fit_lm(cal_ctx* c, double* x, tdcr_calib_result* res, char* err, size_t err_sz) {
  int n = cal_n_residual(c), p = c->n_x, info = 0;
  if (n < p)
    return tdcr_errf(TDCR_EINVAL, err, err_sz,
                     "calibrate: %d residuals for %d parameters: too few training readings", n, p);
  lm_user u = {c, {0}, malloc((size_t)n * sizeof(double))};
  gsl_multifit_nlinear_parameters prm = gsl_multifit_nlinear_default_parameters();
  prm.trs = gsl_multifit_nlinear_trs_lm;
  gsl_multifit_nlinear_workspace* w =
      u.f2 ? gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &prm, (size_t)n, (size_t)p)
           : NULL;
  if (!w) {
    free(u.f2);
    return tdcr_errf(TDCR_EINVAL, err, err_sz, "calibrate: out of memory"), TDCR_ENOMEM;
  }
  gsl_multifit_nlinear_fdf fdf = {lm_f, lm_df, NULL, (size_t)n, (size_t)p, &u, 0, 0, 0};
  gsl_vector_view xv = gsl_vector_view_array(x, (size_t)p);
  int st = gsl_multifit_nlinear_init(&xv.vector, &fdf, w);
  int max_iter = c->o->max_eval / (2 * p + 1) + 1; /* an iteration costs 2p + 1 vectors */
  if (st == GSL_SUCCESS)
    st = gsl_multifit_nlinear_driver((size_t)max_iter, c->o->xtol, 1e-12, 1e-14, NULL, NULL, &info,
                                     w);
  clamp(c, gsl_multifit_nlinear_position(w)->data, x);
  res->gsl_status = st;
  res->stopped = c->stop              ? "progress"
                 : st == GSL_EMAXITER ? "max_eval"
                 : st != GSL_SUCCESS  ? "failure"
                 : info == 1          ? "xtol"
                 : info == 2          ? "gtol"
                                      : "ftol";
  if (!c->fatal) lm_errors(c, w, n, res);
  gsl_multifit_nlinear_free(w);
  free(u.f2);
  if (c->fatal)
    return tdcr_errf(TDCR_EINVAL, err, err_sz, "calibrate: %s", tdcr_status_str(c->fatal)),
           c->fatal;
  return TDCR_OK;
}
