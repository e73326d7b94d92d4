/* tdcr_calibrate.h: measured shapes and the calibration of a robot's
 * parameters against them (the paper's section V-B/C, Tables I and II).
 *
 * A measurements file (configs/measurements/README.md) names a robot and
 * lists readings: a lock sequence (exactly a sequence file's steps) and the
 * measured positions of some disk centres after its last step, in a
 * measurement frame. A measured point p is compared with the model's disk
 * centre after Rz(gamma) Ry(beta) Rx(alpha) p (docs/conventions.md,
 * Measurements). The calibration fits Young's modulus, that base rotation,
 * the capstan friction and the pretension on a training subset (chosen with
 * a seed) by NLopt's Nelder-Mead (the paper's fminsearch) on the mean
 * distance, or by GSL's trust-region Levenberg-Marquardt on the vector of
 * position differences (which also gives standard errors), and reports the
 * errors of every reading, train and test.
 *
 * Every reading keeps its own tdcr_data and the equilibria of its last
 * evaluation: the next evaluation starts each step's solve from them
 * (warm start), and a change of the base rotation alone solves nothing.
 * A reading whose sequence does not converge counts with a penalty and is
 * reported as such; it is never dropped.
 *
 * Units are SI; *_deg keys are converted once by the reader. The library
 * never prints: progress goes to a callback. Call gsl_set_error_handler_off()
 * once at start-up (tdcr_model.h).
 */
#ifndef TDCR_CALIBRATE_H
#define TDCR_CALIBRATE_H

#include <stdio.h>

#include "tdcr_model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------ sizes */

#define TDCR_MEAS_MAX_STEPS 8   /* steps of one reading */
#define TDCR_MEAS_MAX_POINTS 32 /* measured disks of one reading */
#define TDCR_MEAS_MAX_ROBOTS 4  /* distinct robots of one file */
#define TDCR_MEAS_LABEL 48      /* label length incl. NUL */
#define TDCR_CAL_MAX_PARAMS 6   /* E, alpha, beta, gamma, friction, pretension */

/* ------------------------------------------------------------ measurements */

typedef struct tdcr_meas_point {
  int disk;           /* 0..n */
  double position[3]; /* measured centre, m, measurement frame */
} tdcr_meas_point;

typedef struct tdcr_reading {
  char label[TDCR_MEAS_LABEL]; /* groups the statistics (a column of Table I) */
  int robot;                   /* index into tdcr_measurements.robot */
  int line;                    /* 1-based line of the reading in its file, 0 if none */
  int n_step;
  tdcr_step step[TDCR_MEAS_MAX_STEPS];
  int n_point; /* measured disks, ascending, each at most once */
  tdcr_meas_point point[TDCR_MEAS_MAX_POINTS];
} tdcr_reading;

/* Parameters a calibration may fit (bits of tdcr_calib_opts.params). */
enum {
  TDCR_CAL_YOUNGS = 1,     /* youngs_modulus, Pa */
  TDCR_CAL_ROTATION = 2,   /* base_rotation: alpha, beta, gamma, rad */
  TDCR_CAL_FRICTION = 4,   /* friction, 1 */
  TDCR_CAL_PRETENSION = 8, /* pretension, N */
  TDCR_CAL_PARAMS_DEFAULT = TDCR_CAL_YOUNGS | TDCR_CAL_ROTATION
};

typedef enum tdcr_cal_objective {
  TDCR_CAL_TIP = 0,  /* mean distance of each reading's last measured disk (the paper's) */
  TDCR_CAL_DISKS = 1 /* mean distance over every measured disk */
} tdcr_cal_objective;

typedef enum tdcr_cal_algorithm {
  TDCR_CAL_NELDERMEAD = 0, /* NLopt LN_NELDERMEAD on the mean distance */
  TDCR_CAL_LM = 1          /* GSL gsl_multifit_nlinear (trust region, LM) on the differences */
} tdcr_cal_algorithm;

/* Progress of a calibration: evaluations so far and the best objective (m).
 * Return nonzero to stop. */
typedef int (*tdcr_calib_progress)(int n_eval, double best, void* user);

typedef struct tdcr_calib_opts {
  int params; /* TDCR_CAL_* bits; 0: evaluate the robot as it is */
  tdcr_cal_objective objective;
  int train;          /* readings in the training set, chosen with seed; -1: all */
  unsigned long seed; /* training set choice */
  tdcr_cal_algorithm algorithm;
  double xtol;    /* stop when a step moves every scaled parameter by less (E/E0, deg, 1, N) */
  double ftol;    /* stop when the objective changes by less, m */
  int max_eval;   /* objective evaluations (each solves every training reading) */
  double penalty; /* error counted for a reading that does not converge, m; <= 0: the length */
  int cold; /* 1: no warm start (every step from the previous step's equilibrium); for comparison */
  tdcr_solve_opts solve;        /* model options of every solve */
  tdcr_calib_progress progress; /* nullable */
  void* user;
} tdcr_calib_opts;

/* Defaults: E and base rotation, tip objective, train 25, seed 1,
 * Nelder-Mead, xtol 1e-7, ftol 1e-12 m, max_eval 4000, penalty = length,
 * tdcr_solve_opts_default. */
void tdcr_calib_opts_default(tdcr_calib_opts* o);

typedef struct tdcr_measurements {
  char* path;        /* file, or NULL */
  char* robot_path;  /* the file's robot, resolved relative to the file */
  double gravity[3]; /* m/s^2, base frame (copied into every step) */
  int n_robot;       /* robot[0] is the file's robot:, others come from readings' robot: */
  tdcr_robot* robot[TDCR_MEAS_MAX_ROBOTS]; /* owned, finalized */
  char* robot_paths[TDCR_MEAS_MAX_ROBOTS]; /* owned */
  int n_reading;
  tdcr_reading* reading;     /* (n_reading) */
  tdcr_calib_opts calib;     /* the file's calibration block over tdcr_calib_opts_default */
  int robot_line, robot_col; /* position of robot: (messages) */
} tdcr_measurements;

/* Read a measurements file (format in configs/measurements/README.md) and
 * the robots it names. Caller owns the result (tdcr_measurements_destroy).
 * Returns NULL with "FILE:LINE:COL: message" in err. Nullable: err. */
tdcr_measurements* tdcr_measurements_load(const char* path, char* err, size_t err_sz);
/* tdcr_measurements_load with limits on what the file holds (readings, ...;
 * NULL: the defaults, docs/limits.md). */
tdcr_measurements* tdcr_measurements_load_limited(const char* path, const tdcr_input_limits* lim,
                                                  char* err, size_t err_sz);
/* Same from a string; name is FILE in messages and the base of relative
 * robot paths. */
tdcr_measurements* tdcr_measurements_load_string(const char* yaml, const char* name, char* err,
                                                 size_t err_sz);
/* Nullable: m. */
void tdcr_measurements_destroy(tdcr_measurements* m);

/* Write m as a measurements file to f: robot_ref is written as robot: (a
 * path as seen from the file), reading robots other than robot[0] as
 * their robot_paths; the calibration block is the one of m->calib, the
 * measured positions with 9 significant digits (1e-9 m at most). Returns
 * TDCR_OK or TDCR_EIO. */
tdcr_status tdcr_measurements_write(FILE* f, const tdcr_measurements* m, const char* robot_ref,
                                    const char* comment);

/* ------------------------------------------------------------ synthetic data */

/* What tdcr_measurements_synthesize makes: readings in the style of the
 * paper's cases on the given robots (tensions 50-450 g on top of the
 * robots' pretension, 2-3 steps, locks engaged progressively from the base
 * mechanism; readings with a tip weight of 2-5 g hung from the last disk
 * in a final step), measured at every measure_every-th disk, from the
 * model itself with known parameters, rotated into the measurement frame by
 * the inverse of the base rotation and blurred by Gaussian noise. */
typedef struct tdcr_synth_opts {
  double youngs;      /* Pa, the true E given to every robot */
  double rotation[3]; /* rad, the true base rotation (alpha, beta, gamma) */
  double noise;       /* m, standard deviation of each coordinate of a measured point */
  unsigned long seed; /* GSL's mt19937: sequences, weights and noise */
  int n_free;         /* readings in free space, spread over the robots */
  int n_weight;       /* readings with a tip weight (on robot 0 only, as the paper) */
  int measure_every;  /* measured disks: every k-th (4: disks 4, 8, 12, 16) */
} tdcr_synth_opts;

/* Defaults: E 52 GPa, rotation (1.5, -2.0, 3.0) deg, noise 0.3 mm, seed 1,
 * 40 free, 20 weighted, every 4th disk. */
void tdcr_synth_opts_default(tdcr_synth_opts* o);

/* Make a measurements set from robots[0..n_robot-1] (not modified; copies
 * are made with the true E). robot_paths name them for the written file.
 * Readings whose sequence does not converge are redrawn. Caller owns *out.
 * Returns TDCR_OK, TDCR_EINVAL, TDCR_ENOCONV (too many redraws) or
 * TDCR_ENOMEM, with a message in err. Nullable: err. */
tdcr_status tdcr_measurements_synthesize(const tdcr_robot* const* robots, const char* const* paths,
                                         int n_robot, const tdcr_synth_opts* o,
                                         tdcr_measurements** out, char* err, size_t err_sz);

/* ------------------------------------------------------------ calibration */

typedef struct tdcr_calib_param {
  const char* name; /* "youngs_modulus", "base_rotation_alpha", ..., "friction", "pretension" */
  const char* unit; /* "Pa", "rad", "1", "N" */
  double start;     /* the robot file's value (SI) */
  double value;     /* fitted (SI) */
  double std_error; /* standard error from the LM covariance (SI); NAN for Nelder-Mead */
  double lo, hi;    /* bounds (SI) */
} tdcr_calib_param;

typedef struct tdcr_reading_result {
  int train;          /* 1: in the training set */
  int converged;      /* 1 if every step converged */
  int failed_step;    /* 0-based step that did not converge, or -1 */
  tdcr_status status; /* of the failed step (TDCR_OK if none) */
  double residual;    /* of the failed step, N*m */
  double objective;   /* this reading's objective term, m (the penalty when not converged) */
  double error[TDCR_MEAS_MAX_POINTS];        /* m per measured point; NAN when not converged */
  double predicted[TDCR_MEAS_MAX_POINTS][3]; /* model's disk centre, m, base frame */
  double measured[TDCR_MEAS_MAX_POINTS][3];  /* measured point after the rotation, m */
} tdcr_reading_result;

typedef struct tdcr_calib_result {
  int n_param;
  tdcr_calib_param param[TDCR_CAL_MAX_PARAMS];
  double youngs, friction, pretension; /* fitted values (SI); the start ones when not fitted */
  double rotation[3];                  /* rad */
  int n_eval;          /* objective evaluations (Nelder-Mead) or residual vectors (LM) */
  int n_solve;         /* tdcr_solve_step calls */
  int n_warm;          /* of which started from the last evaluation's equilibrium */
  int nlopt_result;    /* NLopt's return code (Nelder-Mead), else 0 */
  int gsl_status;      /* GSL's return code (LM), else 0 */
  const char* stopped; /* why the fit ended ("xtol", "ftol", "max_eval", "none", ...) */
  double objective;    /* training objective at the fitted values, m */
  double time_s;       /* wall time of the fit and the final evaluation */
  int n_reading;
  tdcr_reading_result* reading; /* (n_reading), owned */
  int n_unconverged;            /* readings that did not converge at the fitted values */
} tdcr_calib_result;

/* Fit the parameters in o->params to m's training readings (the robots of m
 * are not modified: the fit works on copies), then evaluate every reading at
 * the fitted values. res is filled (release with tdcr_calib_result_release).
 * Returns TDCR_OK (also when readings did not converge: see
 * res->n_unconverged), TDCR_EINVAL (bad options, message in err),
 * TDCR_ENOMEM. Nullable: err. */
tdcr_status tdcr_calibrate(const tdcr_measurements* m, const tdcr_calib_opts* o,
                           tdcr_calib_result* res, char* err, size_t err_sz);

/* Nullable: res. */
void tdcr_calib_result_release(tdcr_calib_result* res);

/* Count, mean, median, minimum and maximum of x[0..n-1] (NAN entries
 * skipped; all NAN when none is left). scratch holds n doubles. */
typedef struct tdcr_err_stats {
  int count;
  double mean, median, min, max;
} tdcr_err_stats;
void tdcr_err_stats_compute(const double* x, int n, double* scratch, tdcr_err_stats* out);

/* The text of robot file `text` (as read) with the fitted values in place
 * of the file's youngs_modulus, friction, pretension (or pretension_g) and
 * base_rotation_deg, every other byte kept; keys that are absent are added
 * to the robot: mapping (base_rotation_deg, friction under tendons: when
 * that is a block mapping). name is FILE in messages. Returns a malloc'd
 * string owned by the caller, or NULL with a message in err. */
char* tdcr_robot_text_update(const char* text, const char* name, const tdcr_calib_result* res,
                             int params, char* err, size_t err_sz);

#ifdef __cplusplus
}
#endif

#endif /* TDCR_CALIBRATE_H */
