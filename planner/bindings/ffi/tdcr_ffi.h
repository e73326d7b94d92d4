/* tdcr_ffi.h: a flat C API over lockplan for foreign-function interfaces
 * (the Python package's ctypes layer, planner/bindings/python/lockplan; also usable
 * from cffi, Julia's ccall or MATLAB's loadlibrary). Library lockplan::ffi.
 *
 * Why a layer of its own: a ctypes caller cannot see C struct layouts, and
 * mirroring tdcr_data or tdcr_plan field by field would break silently
 * whenever a field is added. Here every argument is a pointer to an opaque
 * lockplan object, an int, a double or a plain array, and each solve copies
 * its results into caller arrays in one call (which keeps the per-call
 * overhead of an interpreter small). Everything else (loading, destroying,
 * tdcr_solve_step, tdcr_compliance, tdcr_goal_load, tdcr_plan_run, ...) is
 * called through the public headers directly.
 *
 * Arrays are row-major doubles in SI units. Functions that take a robot and
 * a data object check that the data was made from that robot (TDCR_EINVAL).
 */
#ifndef TDCR_FFI_H
#define TDCR_FFI_H

#include <stddef.h>

#include "tdcr_model.h"
#include "tdcr_calibrate.h"
#include "tdcr_planner.h"
#include "tdcr_stiffness.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------ robots */

/* sizes[0..3] = n_disk, n_tendon, n_backbone, n_lock. */
void tdcr_ffi_robot_sizes(const tdcr_robot* r, int sizes[4]);
/* Backbone length, m. */
double tdcr_ffi_robot_length(const tdcr_robot* r);
/* Disks carrying a mechanism (n_lock values, ascending). */
void tdcr_ffi_robot_locks(const tdcr_robot* r, int* out);
/* File the robot was loaded from, or NULL (owned by r). */
const char* tdcr_ffi_robot_path(const tdcr_robot* r);

/* ------------------------------------------------------------ steps */

/* n zeroed steps (caller owns, tdcr_ffi_steps_destroy), NULL on no memory
 * or n < 1. */
tdcr_step* tdcr_ffi_steps_create(int n);
/* Nullable: s. */
void tdcr_ffi_steps_destroy(tdcr_step* s);
/* Step i of an array of steps. */
tdcr_step* tdcr_ffi_step_at(tdcr_step* steps, int i);

/* Fill step s: engaged lock disks (n_lock, strictly ascending, on
 * mechanisms of r), applied tensions (n_tension = r->n_tendon values, N;
 * the robot's pretension is added by the solve) and gravity (m/s^2, base
 * frame). Loads are cleared. Returns TDCR_OK or TDCR_EINVAL with a message. */
tdcr_status tdcr_ffi_step_set(const tdcr_robot* r, tdcr_step* s, int n_lock, const int* lock,
                              int n_tension, const double* tension, const double gravity[3],
                              char* err, size_t err_sz);

/* Make step s (filled by tdcr_ffi_step_set, whose tensions it then does
 * not use) displacement-driven (docs/displacement.md): n = r->n_tendon
 * displacements (m, how far each tendon is pulled in from where it lies in
 * the straight robot) and, nullable, friction directions fric (-1, 0, 1
 * each; NULL or 0: the solve decides). Returns TDCR_OK or TDCR_EINVAL with a
 * message. */
tdcr_status tdcr_ffi_step_set_displacement(const tdcr_robot* r, tdcr_step* s, int n,
                                           const double* disp, const int* fric, char* err,
                                           size_t err_sz);

/* 1 if step s is displacement-driven, then its displacements and friction
 * directions into disp and fric (room for TDCR_MAX_TENDONS each), else 0.
 * Nullable: disp, fric. */
int tdcr_ffi_step_displacement(const tdcr_step* s, double* disp, int* fric);

/* Add a load (force N, moment N*m, base frame) on disk 1..n of step s.
 * Returns TDCR_OK or TDCR_EINVAL (disk out of range, too many loads). */
tdcr_status tdcr_ffi_step_add_load(const tdcr_robot* r, tdcr_step* s, int disk,
                                   const double force[3], const double moment[3], char* err,
                                   size_t err_sz);

/* Read step s: *n_lock, lock (room for TDCR_MAX_LOCKS), tension (room for
 * TDCR_MAX_TENDONS), gravity (3), *n_load, *line. Nullable: every output. */
void tdcr_ffi_step_get(const tdcr_step* s, int* n_lock, int* lock, double* tension, double* gravity,
                       int* n_load, int* line);

/* Load i (0..n_load-1) of step s: *disk, force (3, N), moment (3, N*m).
 * Returns TDCR_OK or TDCR_EINVAL (i out of range). */
tdcr_status tdcr_ffi_step_load(const tdcr_step* s, int i, int* disk, double* force, double* moment);

/* ------------------------------------------------------------ sequences */

int tdcr_ffi_sequence_n_step(const tdcr_sequence* q);
/* The sequence's steps (owned by q). */
tdcr_step* tdcr_ffi_sequence_steps(const tdcr_sequence* q);
/* Robot file the sequence names, resolved (owned by q), or NULL. */
const char* tdcr_ffi_sequence_robot_path(const tdcr_sequence* q);

/* ------------------------------------------------------------ solves */

/* The tendons at d's last equilibrium (r->n_tendon values each): tension
 * (N, pretension included), displacement (m: path-length change plus
 * stretch), friction direction (+1 loading, -1 unloading); *n_active the
 * taut tendons of a displacement-driven step (0 after a tension-driven
 * one). Nullable: every output. */
void tdcr_ffi_data_tendons(const tdcr_robot* r, const tdcr_data* d, double* tension,
                           double* displacement, int* fric_dir, int* n_active);

/* The last failure message of d (owned by d). */
const char* tdcr_ffi_data_errmsg(const tdcr_data* d);

/* One step from d's current equilibrium (tdcr_solve_step), then its
 * results: pos (3*(n+1), m), rot (9*(n+1), rows of each disk frame),
 * info[0..3] = converged, iterations, locked portions, model used
 * (tdcr_model_kind), *residual (N*m). A step that did not converge leaves
 * NaN in pos and rot: its shape is never a result. Returns the solve's
 * status. Nullable: pos, rot, info, residual. */
tdcr_status tdcr_ffi_solve_step(const tdcr_robot* r, tdcr_data* d, const tdcr_step* s, double* pos,
                                double* rot, int* info, double* residual);

/* Reset d to the straight start, then solve steps[0..n_step-1] in order.
 * Per step k: pos + 3(n+1)k, rot + 9(n+1)k, converged[k], residual[k],
 * iterations[k]. The first step that does not converge ends the run: it
 * and the steps after it get converged 0 and NaN shapes (a later step has
 * no defined start). Returns TDCR_OK or the failing step's status; *failed
 * gets its 0-based index (-1 if none). Nullable: every output. */
tdcr_status tdcr_ffi_solve_sequence(const tdcr_robot* r, tdcr_data* d, const tdcr_step* steps,
                                    int n_step, double* pos, double* rot, int* converged,
                                    double* residual, int* iterations, int* failed);

/* ------------------------------------------------------------ stiffness */

/* CMI of a compliance matrix C (36, SI): vals[0..7] = cmi6_si, cmi6_mm,
 * cmi3_si, cmi3_mm and their log10s; sv6 (6) and sv3 (3) the singular
 * values. Returns tdcr_cmi_compute's status. Nullable: sv6, sv3. */
tdcr_status tdcr_ffi_cmi(const double C[36], double vals[8], double* sv6, double* sv3);

/* The reversed-order counterpart of fwd (tdcr_counterpart): out has room
 * for n_step steps; *found is 1 when it exists, else reason says why.
 * Returns tdcr_counterpart's status. */
tdcr_status tdcr_ffi_counterpart(const tdcr_robot* r, const tdcr_step* fwd, int n_step,
                                 tdcr_step* out, int* found, char* reason, size_t reason_sz);

/* ------------------------------------------------------------ plans */

/* Robot file a goal names (resolved, owned by g), or NULL. */
const char* tdcr_ffi_goal_robot_path(const tdcr_goal* g);
/* The largest seed a goal's search takes from a caller (as `lockplan plan
 * --seed`): 2^32 - 1. */
#define TDCR_FFI_SEED_MAX 4294967295UL
/* Override a goal's search settings: the seed when set_seed is non-zero
 * (0..TDCR_FFI_SEED_MAX), the time limit (s) when time_limit_s > 0 (0:
 * keep the goal's). Returns TDCR_OK, or TDCR_EINVAL with a message and g
 * unchanged for a seed out of range or a time limit that is negative, NaN
 * or infinite. */
tdcr_status tdcr_ffi_goal_set_search(tdcr_goal* g, int set_seed, unsigned long seed,
                                     double time_limit_s, char* err, size_t err_sz);

/* ival[0..4] = reached, alternatives, structures scored, structures
 * refined, stopped; dval[0..1] = model solves, wall time (s). */
void tdcr_ffi_plan_summary(const tdcr_plan* p, int ival[5], double dval[2]);

/* Alternative i (0 = the plan): ival[0..7] = steps, converged, shape_ok,
 * cmi_ok, reached, origin (tdcr_plan_origin), pair, status; dval[0..6] =
 * worst (error / tolerance), disk error (m), measure (SI), free length (m),
 * tip (3, m). Returns its steps (owned by p), or NULL when i is out of
 * range. Nullable: ival, dval. */
const tdcr_step* tdcr_ffi_plan_alt(const tdcr_plan* p, int i, int ival[8], double dval[7]);

/* Alternative i's lock structure as text ("{0} -> {0,8}"), into buf. */
void tdcr_ffi_plan_alt_structure(const tdcr_plan* p, int i, char* buf, size_t sz);

/* ------------------------------------------------------------ calibration */

/* A calibration of a measurements file with its own calibration block, as
 * `lockplan calibrate` does; algorithm -1: the file's, else
 * tdcr_cal_algorithm. Owned by the caller (tdcr_ffi_calib_destroy); NULL with
 * the message (FILE:LINE:COL for the file) in err. */
typedef struct tdcr_ffi_calib tdcr_ffi_calib;
tdcr_ffi_calib* tdcr_ffi_calibrate(const char* path, int algorithm, char* err, size_t err_sz);
void tdcr_ffi_calib_destroy(tdcr_ffi_calib* c);

/* ival[0..4] = parameters, readings, evaluations, model solves, readings
 * not converged; dval[0..8] = E (Pa), friction, pretension (N), base
 * rotation (3, rad), training objective (m), time (s), robot length (m). */
void tdcr_ffi_calib_summary(const tdcr_ffi_calib* c, int ival[5], double dval[9]);

/* Parameter i: returns its name (NULL out of range); dval[0..4] = start,
 * value, standard error (NaN for Nelder-Mead), lower, upper bound (SI). */
const char* tdcr_ffi_calib_param(const tdcr_ffi_calib* c, int i, double dval[5]);

/* Reading i: returns its label (NULL out of range); ival[0..2] = in the
 * training set, converged, measured points n; disks (n) and error (n, m) of
 * each measured point (NaN when not converged). disks and error hold
 * TDCR_MEAS_MAX_POINTS. */
const char* tdcr_ffi_calib_reading(const tdcr_ffi_calib* c, int i, int ival[3], int* disks,
                                   double* error);

#ifdef __cplusplus
}
#endif

#endif /* TDCR_FFI_H */
