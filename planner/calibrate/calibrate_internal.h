/* calibrate_internal.h: what the files of the calibration share (calibrate.c:
 * readings, warm starts and the objective; calib_fit.c: Nelder-Mead and
 * Levenberg-Marquardt). Not included outside planner/calibrate/. */
#ifndef TDCR_CALIB_INTERNAL_H
#define TDCR_CALIB_INTERNAL_H

#include "tdcr_calibrate.h"
#include "tdcr_clock.h"
#include "tdcr_math.h"
#include "tdcr_yaml.h"

/* Kinds of entries of the scaled parameter vector x. */
enum { CAL_X_E, CAL_X_ALPHA, CAL_X_BETA, CAL_X_GAMMA, CAL_X_MU, CAL_X_PRE };

/* One reading's model: its own data, and the equilibria of its last
 * converged evaluation (q and portion moments after every step), from
 * which the next evaluation starts each step. */
typedef struct cal_reading {
  const tdcr_reading* rd;
  int robot; /* index into the context's robots */
  tdcr_data* d;
  tdcr_state* prev;    /* equilibrium before the step being solved */
  double* q_last;      /* 3 n per step */
  double* m_last;      /* 3 TDCR_MAX_LOCKS per step */
  int* n_portion_last; /* per step */
  int have_last;       /* q_last/m_last hold a converged evaluation */
  double mat[3];       /* material (E, mu, pretension) pred was computed with */
  int valid;           /* pred, converged... belong to mat */
  int converged, failed_step;
  tdcr_status status;
  double residual;
  double pred[TDCR_MEAS_MAX_POINTS][3];
} cal_reading;

typedef struct cal_ctx {
  const tdcr_measurements* m;
  const tdcr_calib_opts* o;
  int n_robot;
  tdcr_robot* robot[TDCR_MEAS_MAX_ROBOTS]; /* copies whose material the fit changes */
  double robot_mat[TDCR_MEAS_MAX_ROBOTS][3];
  cal_reading* cr; /* (m->n_reading) */
  int n_train;
  int* train; /* indices of the training readings, ascending */
  int n_x;
  int kind[TDCR_CAL_MAX_PARAMS];     /* CAL_X_* of each x entry */
  double scale[TDCR_CAL_MAX_PARAMS]; /* SI value = scale * x (E: x = E / E_start) */
  double lo[TDCR_CAL_MAX_PARAMS], hi[TDCR_CAL_MAX_PARAMS], x0[TDCR_CAL_MAX_PARAMS];
  double step[TDCR_CAL_MAX_PARAMS]; /* Nelder-Mead's initial simplex, scaled */
  double start_mat[3], start_rot[3];
  double penalty; /* m */
  int n_eval, n_solve, n_warm;
  double best;
  int stop;          /* the progress callback asked to stop */
  tdcr_status fatal; /* a failure that is not a reading's (no memory) */
  void* nlopt;       /* the Nelder-Mead run's nlopt_opt, to force a stop */
} cal_ctx;

/* SI material (E, mu, pretension) and rotation (rad) of scaled x. */
void cal_values(const cal_ctx* c, const double* x, double mat[3], double rot[3]);

/* Solve reading i at material mat (nothing is solved when its last
 * evaluation had the same material). Returns TDCR_OK (converged or not:
 * see c->cr[i]) or TDCR_ENOMEM / TDCR_EINVAL (sets c->fatal). */
tdcr_status cal_solve_reading(cal_ctx* c, int i, const double mat[3]);

/* Error of measured point k of reading i under rotation rot (m), with the
 * rotated measured point in meas (nullable); NAN when not converged. */
double cal_point_error(const cal_ctx* c, int i, int k, const double rot[3], double meas[3]);

/* The training objective at scaled x (mean distance, m, penalties
 * included); counts an evaluation and calls the progress callback. */
double cal_objective(cal_ctx* c, const double* x);

/* Residual vector at x for LM: 3 components per used point of every
 * training reading. Returns the count (cal_n_residual) or -1 on a fatal
 * failure. */
int cal_n_residual(const cal_ctx* c);
int cal_residuals(cal_ctx* c, const double* x, double* f);

/* The two fits: x (n_x, from x0) gets the result; res gets counters, codes
 * and, for LM, the standard errors (SI). */
tdcr_status cal_fit_neldermead(cal_ctx* c, double* x, tdcr_calib_result* res, char* err,
                               size_t err_sz);
tdcr_status cal_fit_lm(cal_ctx* c, double* x, tdcr_calib_result* res, char* err, size_t err_sz);

#endif /* TDCR_CALIB_INTERNAL_H */
