/* calib_objective.c: the readings' model and the calibration objective
 * (calibrate.c's driver and calib_fit.c's optimisers call it; it calls
 * neither): a reading's sequence solved with warm starts, its measured
 * points' errors, the objective and the residual vector of the fits.
 */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "calibrate_internal.h"

#define DEG (TDCR_PI / 180.0)

void cal_values(const cal_ctx* c, const double* x, double mat[3], double rot[3]) {
  memcpy(mat, c->start_mat, 3 * sizeof(double));
  memcpy(rot, c->start_rot, 3 * sizeof(double));
  for (int j = 0; j < c->n_x; j++) {
    double v = c->scale[j] * x[j];
    switch (c->kind[j]) {
      case CAL_X_E:
        mat[0] = v;
        break;
      case CAL_X_MU:
        mat[1] = v;
        break;
      case CAL_X_PRE:
        mat[2] = v;
        break;
      default:
        rot[c->kind[j] - CAL_X_ALPHA] = v;
    }
  }
}

/* ------------------------------------------------------------ one reading */

static void keep_step(const tdcr_robot* r, cal_reading* cr, int k) {
  int n3 = 3 * r->n_disk;
  memcpy(cr->q_last + (size_t)k * n3, cr->d->q, (size_t)n3 * sizeof(double));
  cr->n_portion_last[k] = cr->d->n_portion;
  for (int p = 0; p < cr->d->n_portion; p++)
    memcpy(cr->m_last + (size_t)k * 3 * TDCR_MAX_LOCKS + 3 * p, cr->d->portion[p].moment,
           3 * sizeof(double));
}

/* Step k from the last evaluation's equilibrium of step k; 1 if it
 * converged, 0 (d back at the previous equilibrium) if not. */
/* From the previous equilibrium (saved in cr->prev) with step k's
 * portions formed: put in the last evaluation's configuration and moments
 * of step k and solve; on failure d is back at cr->prev. */
static int warm_guess(cal_ctx* c, const tdcr_robot* r, cal_reading* cr, int k) {
  const tdcr_step* s = &cr->rd->step[k];
  int n_portion = s->n_lock > 1 ? s->n_lock - 1 : 0;
  if (n_portion != cr->n_portion_last[k]) return 0;
  int n3 = 3 * r->n_disk;
  memcpy(cr->d->q, cr->q_last + (size_t)k * n3, (size_t)n3 * sizeof(double));
  /* the portions are those of step k already, or (same_portions) none */
  for (int p = 0; p < cr->d->n_portion && p < n_portion; p++)
    memcpy(cr->d->portion[p].moment, cr->m_last + (size_t)k * 3 * TDCR_MAX_LOCKS + 3 * p,
           3 * sizeof(double));
  c->n_solve++;
  c->n_warm++;
  if (tdcr_solve_step(r, cr->d, s) == TDCR_OK) return 1;
  tdcr_state_restore(r, cr->d, cr->prev);
  return 0;
}

/* 1 if step s forms no portion that d does not already hold: the same
 * engaged set, or at most one lock before and after (no portion at all) */
static int same_portions(const tdcr_data* d, const tdcr_step* s) {
  if (d->n_engaged <= 1 && s->n_lock <= 1) return 1;
  return d->n_engaged == s->n_lock &&
         memcmp(d->engaged, s->lock, (size_t)s->n_lock * sizeof(int)) == 0;
}

static int warm_step(cal_ctx* c, const tdcr_robot* r, cal_reading* cr, int k) {
  const tdcr_reading* rd = cr->rd;
  if (same_portions(cr->d, &rd->step[k])) {
    tdcr_state_save(cr->d, cr->prev); /* nothing to engage: guess at once */
    return warm_guess(c, r, cr, k);
  }
  tdcr_step engage;
  if (k > 0) {
    engage = rd->step[k - 1]; /* the scene of the current equilibrium */
  } else {
    memset(&engage, 0, sizeof engage); /* the straight start's: no applied tension */
    memcpy(engage.gravity, rd->step[0].gravity, sizeof engage.gravity);
  }
  engage.n_lock = rd->step[k].n_lock;
  memcpy(engage.lock, rd->step[k].lock, sizeof engage.lock);
  c->n_solve++;
  if (tdcr_solve_step(r, cr->d, &engage) != TDCR_OK) return 0;
  tdcr_state_save(cr->d, cr->prev);
  return warm_guess(c, r, cr, k);
}

/* Robot k's material for the fit's (E, mu, pretension) of robot 0: E scales
 * every robot's own file value alike (the same rods), a fitted friction or
 * pretension is the same for all, one that is not fitted stays each file's. */
static void robot_material(const cal_ctx* c, int k, const double mat[3], double mk[3]) {
  const tdcr_robot* r = c->m->robot[k];
  mk[0] = r->youngs * (mat[0] / c->start_mat[0]);
  mk[1] = (c->o->params & TDCR_CAL_FRICTION) ? mat[1] : r->friction;
  mk[2] = (c->o->params & TDCR_CAL_PRETENSION) ? mat[2] : r->pretension;
}

tdcr_status cal_solve_reading(cal_ctx* c, int i, const double mat[3]) {
  cal_reading* cr = &c->cr[i];
  if (cr->valid && memcmp(cr->mat, mat, sizeof cr->mat) == 0) return TDCR_OK;
  tdcr_robot* r = c->robot[cr->robot];
  double mk[3];
  robot_material(c, cr->robot, mat, mk);
  if (memcmp(c->robot_mat[cr->robot], mk, sizeof mk) != 0) {
    tdcr_status st = tdcr_robot_set_material(r, mk[0], mk[1], mk[2], NULL, 0);
    if (st) return c->fatal = st;
    memcpy(c->robot_mat[cr->robot], mk, sizeof mk);
  }
  tdcr_data_reset(r, cr->d);
  cr->converged = 1;
  cr->failed_step = -1;
  cr->status = TDCR_OK;
  cr->residual = 0.0;
  for (int k = 0; k < cr->rd->n_step; k++) {
    if (cr->have_last && !c->o->cold && warm_step(c, r, cr, k)) {
      keep_step(r, cr, k);
      continue;
    }
    c->n_solve++;
    tdcr_status st = tdcr_solve_step(r, cr->d, &cr->rd->step[k]);
    if (st == TDCR_EINVAL) return c->fatal = st; /* the reader checked every step */
    if (st) {
      cr->converged = 0;
      cr->failed_step = k;
      cr->status = st;
      cr->residual = cr->d->residual;
      break;
    }
    keep_step(r, cr, k);
  }
  cr->have_last = cr->converged;
  for (int k = 0; cr->converged && k < cr->rd->n_point; k++)
    memcpy(cr->pred[k], cr->d->pos + 3 * cr->rd->point[k].disk, 3 * sizeof(double));
  memcpy(cr->mat, mat, sizeof cr->mat);
  cr->valid = 1;
  return TDCR_OK;
}

double cal_point_error(const cal_ctx* c, int i, int k, const double rot[3], double meas[3]) {
  const cal_reading* cr = &c->cr[i];
  double R[9], p[3];
  const double* q = cr->rd->point[k].position;
  /* a rotation that is not fitted is each reading's robot file's */
  tdcr_base_rotation_matrix(
      (c->o->params & TDCR_CAL_ROTATION) ? rot : c->m->robot[cr->robot]->base_rotation, R);
  for (int a = 0; a < 3; a++) p[a] = R[3 * a] * q[0] + R[3 * a + 1] * q[1] + R[3 * a + 2] * q[2];
  if (meas) memcpy(meas, p, sizeof p);
  if (!cr->converged) return (double)NAN;
  double dx = cr->pred[k][0] - p[0], dy = cr->pred[k][1] - p[1], dz = cr->pred[k][2] - p[2];
  return sqrt(dx * dx + dy * dy + dz * dz);
}

/* ------------------------------------------------------------ objective */

/* first and one-past-last point of reading i the objective uses */
static void used_points(const cal_ctx* c, int i, int* k0, int* k1) {
  int n = c->cr[i].rd->n_point;
  *k0 = c->o->objective == TDCR_CAL_TIP ? n - 1 : 0;
  *k1 = n;
}

static int report(cal_ctx* c, double f) {
  c->n_eval++;
  if (f < c->best) c->best = f;
  if (c->o->progress && c->o->progress(c->n_eval, c->best, c->o->user)) c->stop = 1;
  return c->stop;
}

double cal_objective(cal_ctx* c, const double* x) {
  double mat[3], rot[3], sum = 0.0;
  int count = 0;
  cal_values(c, x, mat, rot);
  for (int t = 0; t < c->n_train; t++) {
    int i = c->train[t], k0, k1;
    if (cal_solve_reading(c, i, mat)) return (double)HUGE_VAL;
    used_points(c, i, &k0, &k1);
    for (int k = k0; k < k1; k++, count++)
      sum += c->cr[i].converged ? cal_point_error(c, i, k, rot, NULL) : c->penalty;
  }
  double f = count ? sum / count : 0.0;
  report(c, f);
  return f;
}

int cal_n_residual(const cal_ctx* c) {
  int n = 0;
  for (int t = 0; t < c->n_train; t++) {
    int k0, k1;
    used_points(c, c->train[t], &k0, &k1);
    n += 3 * (k1 - k0);
  }
  return n;
}

int cal_residuals(cal_ctx* c, const double* x, double* f) {
  double mat[3], rot[3], sum = 0.0;
  int n = 0, count = 0;
  cal_values(c, x, mat, rot);
  for (int t = 0; t < c->n_train; t++) {
    int i = c->train[t], k0, k1;
    if (cal_solve_reading(c, i, mat)) return -1;
    used_points(c, i, &k0, &k1);
    for (int k = k0; k < k1; k++, count++) {
      double meas[3];
      double e = cal_point_error(c, i, k, rot, meas);
      for (int a = 0; a < 3; a++)
        f[n++] = c->cr[i].converged ? c->cr[i].pred[k][a] - meas[a] : c->penalty / sqrt(3.0);
      sum += c->cr[i].converged ? e : c->penalty;
    }
  }
  report(c, count ? sum / count : 0.0);
  return n;
}
