/* calibrate.c: the driver tdcr_calibrate: the fit's parameters, its
 * training readings, the fit (calib_fit.c) of the objective
 * (calib_objective.c) and the final evaluation.
 *
 * Every reading has its own tdcr_data. A sequence is solved from the
 * straight start step by step; when the reading's last evaluation
 * converged, each step starts from that evaluation's equilibrium of the same
 * step (warm start) instead of the previous step's: the step's new locks are
 * first engaged at the current equilibrium by a step that keeps the
 * previous scene (its residual is already zero, so nothing is iterated;
 * the recorded lengths are exactly those of a cold solve), then the last
 * evaluation's configuration and internal moments are put in as the
 * initial guess and the step is solved. A warm solve that fails is redone
 * cold from the previous equilibrium, so the warm start never changes
 * which readings converge, only the cost. The material (E, friction,
 * pretension) is set on the fit's own copies of the robots through
 * tdcr_robot_set_material, which re-derives the stiffnesses; a change of
 * the base rotation alone only re-measures.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "calibrate_internal.h"
#include "tdcr_clock.h"

#define DEG (TDCR_PI / 180.0)

void tdcr_calib_opts_default(tdcr_calib_opts* o) {
  memset(o, 0, sizeof *o);
  o->params = TDCR_CAL_PARAMS_DEFAULT;
  o->objective = TDCR_CAL_TIP;
  o->train = 25;
  o->seed = 1;
  o->algorithm = TDCR_CAL_NELDERMEAD;
  o->xtol = 1e-7;
  o->ftol = 1e-12;
  o->max_eval = 4000;
  o->penalty = 0.0;
  tdcr_solve_opts_default(&o->solve);
}

/* ------------------------------------------------------------ set-up */

/* The fit's parameters in the canonical order E, alpha, beta, gamma,
 * friction, pretension, with their scales, bounds and initial steps. */
static void setup_params(cal_ctx* c, int params) {
  const tdcr_robot* r = c->robot[0];
  c->start_mat[0] = r->youngs;
  c->start_mat[1] = r->friction;
  c->start_mat[2] = r->pretension;
  memcpy(c->start_rot, r->base_rotation, sizeof c->start_rot);
  c->n_x = 0;
  if (params & TDCR_CAL_YOUNGS) {
    int j = c->n_x++;
    c->kind[j] = CAL_X_E;
    c->scale[j] = r->youngs;
    c->lo[j] = 1e9 / r->youngs;
    c->hi[j] = 500e9 / r->youngs;
    c->step[j] = 0.05;
  }
  for (int a = 0; (params & TDCR_CAL_ROTATION) && a < 3; a++) {
    int j = c->n_x++;
    c->kind[j] = CAL_X_ALPHA + a;
    c->scale[j] = DEG;
    c->lo[j] = -30.0;
    c->hi[j] = 30.0;
    c->step[j] = 1.0;
  }
  if (params & TDCR_CAL_FRICTION) {
    int j = c->n_x++;
    c->kind[j] = CAL_X_MU;
    c->scale[j] = 1.0;
    c->lo[j] = 0.0;
    c->hi[j] = 1.0;
    c->step[j] = 0.05;
  }
  if (params & TDCR_CAL_PRETENSION) {
    int j = c->n_x++;
    c->kind[j] = CAL_X_PRE;
    c->scale[j] = 1.0;
    c->lo[j] = 0.0;
    c->hi[j] = 5.0; /* N: about 500 g, past the paper's largest tension */
    c->step[j] = 0.1;
  }
  for (int j = 0; j < c->n_x; j++) {
    double v = c->kind[j] == CAL_X_E     ? 1.0
               : c->kind[j] == CAL_X_MU  ? c->start_mat[1]
               : c->kind[j] == CAL_X_PRE ? c->start_mat[2]
                                         : c->start_rot[c->kind[j] - CAL_X_ALPHA] / DEG;
    c->x0[j] = fmin(fmax(v, c->lo[j]), c->hi[j]);
  }
}

/* Training set: train readings drawn with the seed (a seeded shuffle),
 * ascending; every reading when train is -1 or not less than the count. */
static tdcr_status choose_train(cal_ctx* c) {
  int n = c->m->n_reading, want = c->o->train < 0 || c->o->train > n ? n : c->o->train;
  int* idx = malloc((size_t)n * sizeof *idx);
  if (!idx) return TDCR_ENOMEM;
  for (int i = 0; i < n; i++) idx[i] = i;
  if (want < n) {
    tdcr_rng g;
    tdcr_rng_seed(&g, c->o->seed);
    for (int i = n - 1; i > 0; i--) {
      int j = (int)(tdcr_rng_uniform(&g) * (i + 1));
      int t = idx[i];
      idx[i] = idx[j];
      idx[j] = t;
    }
    tdcr_sort_ints(idx, want);
  }
  c->n_train = want;
  c->train = idx;
  return TDCR_OK;
}

static void ctx_release(cal_ctx* c) {
  for (int i = 0; c->cr && i < c->m->n_reading; i++) {
    tdcr_data_destroy(c->cr[i].d);
    tdcr_state_destroy(c->cr[i].prev);
    free(c->cr[i].q_last);
    free(c->cr[i].m_last);
    free(c->cr[i].n_portion_last);
  }
  free(c->cr);
  free(c->train);
  for (int k = 0; k < c->n_robot; k++) tdcr_robot_destroy(c->robot[k]);
}

static tdcr_status ctx_init(cal_ctx* c, const tdcr_measurements* m, const tdcr_calib_opts* o) {
  memset(c, 0, sizeof *c);
  c->m = m;
  c->o = o;
  c->best = (double)HUGE_VAL;
  for (int k = 0; k < m->n_robot; k++, c->n_robot++) {
    if (!(c->robot[k] = tdcr_robot_copy(m->robot[k]))) return TDCR_ENOMEM;
    c->robot_mat[k][0] = c->robot[k]->youngs;
    c->robot_mat[k][1] = c->robot[k]->friction;
    c->robot_mat[k][2] = c->robot[k]->pretension;
  }
  c->penalty = o->penalty > 0.0 ? o->penalty : m->robot[0]->length;
  if (!(c->cr = calloc((size_t)m->n_reading, sizeof *c->cr))) return TDCR_ENOMEM;
  for (int i = 0; i < m->n_reading; i++) {
    cal_reading* cr = &c->cr[i];
    const tdcr_robot* r = c->robot[m->reading[i].robot];
    size_t ns = (size_t)m->reading[i].n_step;
    cr->rd = &m->reading[i];
    cr->robot = m->reading[i].robot;
    cr->d = tdcr_data_create(r);
    cr->prev = tdcr_state_create(r);
    cr->q_last = malloc(ns * 3 * (size_t)r->n_disk * sizeof(double));
    cr->m_last = malloc(ns * 3 * TDCR_MAX_LOCKS * sizeof(double));
    cr->n_portion_last = malloc(ns * sizeof(int));
    if (!cr->d || !cr->prev || !cr->q_last || !cr->m_last || !cr->n_portion_last)
      return TDCR_ENOMEM;
    cr->d->opts = o->solve;
  }
  setup_params(c, o->params);
  return choose_train(c);
}

/* ------------------------------------------------------------ driver */

static void fill_params(const cal_ctx* c, const double* x, tdcr_calib_result* res) {
  static const char* const NAMES[] = {"youngs_modulus",     "base_rotation_alpha",
                                      "base_rotation_beta", "base_rotation_gamma",
                                      "friction",           "pretension"};
  static const char* const UNITS[] = {"Pa", "rad", "rad", "rad", "1", "N"};
  double mat[3];
  cal_values(c, x, mat, res->rotation);
  res->youngs = mat[0];
  res->friction = mat[1];
  res->pretension = mat[2];
  res->n_param = c->n_x;
  for (int j = 0; j < c->n_x; j++) {
    tdcr_calib_param* p = &res->param[j];
    p->name = NAMES[c->kind[j]];
    p->unit = UNITS[c->kind[j]];
    p->start = c->scale[j] * c->x0[j];
    p->value = c->scale[j] * x[j];
    p->lo = c->scale[j] * c->lo[j];
    p->hi = c->scale[j] * c->hi[j];
    if (c->o->algorithm != TDCR_CAL_LM) p->std_error = (double)NAN; /* LM's are set by the fit */
  }
}

/* every reading at the fitted values */
static tdcr_status final_eval(cal_ctx* c, const double* x, tdcr_calib_result* res) {
  double mat[3], rot[3];
  cal_values(c, x, mat, rot);
  int n = c->m->n_reading;
  if (!(res->reading = calloc((size_t)n, sizeof *res->reading))) return TDCR_ENOMEM;
  res->n_reading = n;
  for (int t = 0; t < c->n_train; t++) res->reading[c->train[t]].train = 1;
  for (int i = 0; i < n; i++) {
    tdcr_reading_result* rr = &res->reading[i];
    const cal_reading* cr = &c->cr[i];
    if (cal_solve_reading(c, i, mat)) return c->fatal;
    rr->converged = cr->converged;
    rr->failed_step = cr->failed_step;
    rr->status = cr->status;
    rr->residual = cr->residual;
    res->n_unconverged += !cr->converged;
    double sum = 0.0;
    int k0 = c->o->objective == TDCR_CAL_TIP ? cr->rd->n_point - 1 : 0;
    for (int k = 0; k < cr->rd->n_point; k++) {
      rr->error[k] = cal_point_error(c, i, k, rot, rr->measured[k]);
      memcpy(rr->predicted[k], cr->pred[k], sizeof rr->predicted[k]);
      if (!cr->converged) rr->predicted[k][0] = rr->predicted[k][1] = rr->predicted[k][2] = NAN;
      if (k >= k0) sum += cr->converged ? rr->error[k] : c->penalty;
    }
    rr->objective = sum / (cr->rd->n_point - k0);
  }
  return TDCR_OK;
}

tdcr_status tdcr_calibrate(const tdcr_measurements* m, const tdcr_calib_opts* o,
                           tdcr_calib_result* res, char* err, size_t err_sz) {
  cal_ctx c;
  double x[TDCR_CAL_MAX_PARAMS];
  double t0 = tdcr_clock_s();
  tdcr_status st;
  memset(res, 0, sizeof *res);
  res->stopped = "none";
  if (o->params & ~(TDCR_CAL_YOUNGS | TDCR_CAL_ROTATION | TDCR_CAL_FRICTION | TDCR_CAL_PRETENSION))
    return tdcr_errf(TDCR_EINVAL, err, err_sz, "calibrate: unknown parameter bits 0x%x", o->params);
  if ((st = ctx_init(&c, m, o))) {
    tdcr_errf(TDCR_EINVAL, err, err_sz, "calibrate: out of memory");
    goto done;
  }
  memcpy(x, c.x0, sizeof x);
  if (c.n_x > 0) {
    st = o->algorithm == TDCR_CAL_LM ? cal_fit_lm(&c, x, res, err, err_sz)
                                     : cal_fit_neldermead(&c, x, res, err, err_sz);
    if (st) goto done;
  }
  res->objective = cal_objective(&c, x);
  if ((st = final_eval(&c, x, res))) {
    tdcr_errf(TDCR_EINVAL, err, err_sz, "calibrate: %s", tdcr_status_str(st));
    goto done;
  }
  fill_params(&c, x, res);
  res->n_eval = c.n_eval;
  res->n_solve = c.n_solve;
  res->n_warm = c.n_warm;
done:
  ctx_release(&c);
  res->time_s = tdcr_clock_s() - t0;
  return st;
}

void tdcr_calib_result_release(tdcr_calib_result* res) {
  if (!res) return;
  free(res->reading);
  memset(res, 0, sizeof *res);
}

/* ------------------------------------------------------------ statistics */

static int cmp_double(const void* a, const void* b) {
  double x = *(const double*)a, y = *(const double*)b;
  return (x > y) - (x < y);
}

void tdcr_err_stats_compute(const double* x, int n, double* scratch, tdcr_err_stats* out) {
  int k = 0;
  double sum = 0.0;
  for (int i = 0; i < n; i++)
    if (!isnan(x[i])) {
      scratch[k++] = x[i];
      sum += x[i];
    }
  out->count = k;
  if (k == 0) {
    out->mean = out->median = out->min = out->max = (double)NAN;
    return;
  }
  qsort(scratch, (size_t)k, sizeof *scratch, cmp_double);
  out->mean = sum / k;
  out->median = k % 2 ? scratch[k / 2] : 0.5 * (scratch[k / 2 - 1] + scratch[k / 2]);
  out->min = scratch[0];
  out->max = scratch[k - 1];
}
