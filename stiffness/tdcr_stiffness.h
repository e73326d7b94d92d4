/* tdcr_stiffness.h: public API of the stiffness module: the tip compliance
 * matrix of an equilibrium, the compliance manipulability index (CMI), the
 * reversed-order actuation strategy of section VI-B of the paper, and the
 * parameter sweeps of section VI-C (CSV rows; their charts are in
 * planner/draw/tdcr_draw.h).
 *
 * Conventions (CONVENTIONS.md, Compliance): the compliance matrix C is 6x6,
 * row-major, SI. It maps a small tip wrench (fx, fy, fz, mx, my, mz) in the
 * base frame (N, N*m) to the tip's displacement (dx, dy, dz in m, rotation
 * vector in rad) in the base frame, with tendon tensions, engaged locks and
 * the lengths the locked portions recorded held fixed.
 *
 * The library never prints. It uses GSL, whose error handler is
 * process-global: call gsl_set_error_handler_off() once at start-up.
 * Memory follows the model's rule: tdcr_compliance_work_create allocates all
 * that tdcr_compliance, tdcr_compliance_fd and tdcr_cmi_compute need, so a
 * loop over equilibria never allocates.
 */
#ifndef TDCR_STIFFNESS_H
#define TDCR_STIFFNESS_H

#include <stddef.h>
#include <stdio.h>

#include "tdcr_model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------ compliance */

/* Scratch space for compliance computations on one robot (the Jacobians,
 * the LU factors and a state snapshot). One per thread, like tdcr_data. */
typedef struct tdcr_compliance_work tdcr_compliance_work;

/* Allocate the work for robot r (finalized; it must outlive the work).
 * Caller owns the result (tdcr_compliance_work_destroy). Returns NULL on
 * no memory. */
tdcr_compliance_work* tdcr_compliance_work_create(const tdcr_robot* r);

/* Nullable: w. */
void tdcr_compliance_work_destroy(tdcr_compliance_work* w);

/* Compliance matrix C (36 values, row-major) at the current converged
 * equilibrium of d, from the linearisation of tdcr_linearize at the tip
 * disk: dF/dx dx + dF/dw dw = 0, so dx = -J^-1 B dw and C = -P J^-1 B,
 * computed with one LU factorisation of J (partial pivoting, in place in
 * the work; no allocation) and six solves. J is the analytic Jacobian
 * whatever d->opts.jacobian says (a forward-difference J limits C to ~5e-6
 * relative accuracy). d is not
 * const: its scratch space is used (its state is unchanged).
 * Returns TDCR_OK; TDCR_EINVAL if d holds no converged equilibrium or was
 * made from another robot; TDCR_ENUMERIC if J is singular or a value is not
 * finite (message in d->errmsg). */
tdcr_status tdcr_compliance(const tdcr_robot* r, tdcr_data* d, tdcr_compliance_work* w,
                            double C[36]);

/* Options of the finite-difference compliance. The defaults balance the
 * O(h^2) truncation against the solver's residual over h: a tip bend of
 * 1e-4 rad gives ~1e-9..1e-8 relative truncation, and a residual of
 * 1e-12 EI/l (1.5e-14 N*m for the ideal 16-disk robot) a few 1e-9 of solver
 * noise (measured: the error grows as h^2 above and as 1/h below). */
typedef struct tdcr_fd_opts {
  double h_force;      /* force step, N; <= 0: 1e-4 EI / l^2 (tip bends ~1e-4 rad) */
  double h_moment;     /* moment step, N*m; <= 0: 1e-4 EI / l */
  double tol_residual; /* residual tolerance of the re-solves, N*m; <= 0: 1e-12 EI / l */
} tdcr_fd_opts;

/* Defaults: all automatic (0), as described above; EI = EI_c + n_b EI_b. */
void tdcr_fd_opts_default(tdcr_fd_opts* o);

/* Compliance by central differences of re-solved equilibria, for testing:
 * for each wrench component c and sign s, solves the step that reproduces
 * the current scene of d (same engaged locks, tensions d->tension minus the
 * robot's pretension, same gravity and loads) plus s*h*e_c as a load on the
 * tip disk, and differences the tip poses (rotation: log(R+ R-^T) / 2h).
 * d's state and solve results are restored afterwards, on success and on
 * failure. Error: O(h^2) truncation plus (solver tolerance) / h.
 * Nullable: o (defaults). Returns TDCR_OK, TDCR_EINVAL (no converged
 * equilibrium, no lock engaged, or no room for the extra load),
 * TDCR_ENOCONV or TDCR_ENUMERIC from a re-solve (message in d->errmsg). */
tdcr_status tdcr_compliance_fd(const tdcr_robot* r, tdcr_data* d, tdcr_compliance_work* w,
                               const tdcr_fd_opts* o, double C[36]);

/* ------------------------------------------------------------ CMI */

/* Compliance manipulability index and principal compliances of one C.
 *
 * CMI = product of the singular values of C. For the square 6x6 matrix it
 * equals |det C|, whose unit is rad^3/N^6 whatever the length unit: a change
 * of length unit scales the displacement rows by s and the moment columns
 * by 1/s, so cmi6 in (mm, N, N*mm, rad) equals cmi6 in SI up to round-off
 * (both are computed, from their own SVDs, and reported). The singular
 * values themselves do depend on the units. The translational 3x3 block
 * (displacement per force) has CMI in m^3/N^3 or mm^3/N^3 (factor 1e9).
 * A CMI of 0 (e.g. the straight robot: inextensible, no axial compliance)
 * has log10 = -HUGE_VAL. */
typedef struct tdcr_cmi {
  double cmi6_si; /* prod of the 6 singular values of C in SI, rad^3/N^6 */
  double cmi6_mm; /* same in (mm, N, N*mm, rad), rad^3/N^6 */
  double cmi3_si; /* prod of the 3 singular values of the force->displacement block, m^3/N^3 */
  double cmi3_mm; /* same, mm^3/N^3 */
  double log10_cmi6_si; /* log10 of the above (unit as above) */
  double log10_cmi6_mm;
  double log10_cmi3_si;
  double log10_cmi3_mm;
  /* Principal compliances: C = U diag(sv) V^T, sv descending. A unit wrench
   * along column i of V gives the displacement sv[i] times column i of U.
   * Columns are stored as rows here: u6[6*i + k] is component k of the i-th
   * output direction. Signs: the largest-magnitude component of each V
   * column is positive. At a symmetric C, U = V. A zero singular value
   * has no defined U column (it may be zero). */
  double sv6[6]; /* SI singular values of C (mixed units: m/N .. rad/(N*m)) */
  double u6[36]; /* displacement directions (m, rad mixed), unit vectors */
  double v6[36]; /* wrench directions (N, N*m mixed), unit vectors */
  double sv3[3]; /* principal translational compliances, m/N */
  double u3[9];  /* principal displacement directions, base frame */
  double v3[9];  /* principal force directions, base frame */
  /* Numerical floor (tdcr_cmi_set_floor; all 0 after tdcr_cmi_compute alone).
   * A singular value of C is known only to within noise (Weyl: an error dC
   * moves every singular value by at most |dC|_2 <= |dC|_F); a CMI whose
   * smallest singular value is within it is rounding noise, not a stiffness
   * (e.g. 1e-35 where the model is rigid in some direction), and is flagged. */
  int has_floor;     /* 1: the fields below are set */
  double noise6;     /* uncertainty of each sv6, SI (mixed units as sv6) */
  double noise3;     /* uncertainty of each sv3, m/N */
  double cmi6_floor; /* smallest resolvable cmi6: sv6[5] replaced by noise6, rad^3/N^6 (SI) */
  double cmi3_floor; /* smallest resolvable cmi3: sv3[2] replaced by noise3, m^3/N^3 */
  int below_floor6;  /* 1: sv6[5] <= noise6: cmi6 (SI and mm) is below the floor */
  int below_floor3;  /* 1: sv3[2] <= noise3: cmi3 (SI and mm) is below the floor */
} tdcr_cmi;

/* Fill out from C (36 values, row-major, SI). No allocation.
 * Returns TDCR_OK, TDCR_EINVAL (non-finite C) or TDCR_ENUMERIC (SVD failed). */
tdcr_status tdcr_cmi_compute(const double C[36], tdcr_cmi* out);

/* The numerical floor of a compliance computation: the change dC (36,
 * row-major, SI) of C when the linearisation's J and B are perturbed by
 * their rounding bound, each entry by a relative N u (N unknowns, u the
 * double precision unit roundoff, a fixed +-1 pattern): the backward error
 * bound of the LU solve, propagated through the conditioning of J. Costs
 * one more tdcr_compliance. Returns its statuses. */
tdcr_status tdcr_compliance_floor(const tdcr_robot* r, tdcr_data* d, tdcr_compliance_work* w,
                                  const double C[36], double dC[36]);

/* Set out's floor fields from dC (tdcr_compliance_floor) after
 * tdcr_cmi_compute: noise = |dC|_F + 6 u sv_max (the SVD's own rounding),
 * per block. No allocation. */
void tdcr_cmi_set_floor(tdcr_cmi* out, const double dC[36]);

/* tdcr_compliance, tdcr_cmi_compute, tdcr_compliance_floor and
 * tdcr_cmi_set_floor in one call: C (36) and its CMI with the floor.
 * Returns their statuses. */
tdcr_status tdcr_compliance_cmi(const tdcr_robot* r, tdcr_data* d, tdcr_compliance_work* w,
                                double C[36], tdcr_cmi* out);

/* ------------------------------------------------------------ reversed-order strategy */

/* Why a sequence has or has no counterpart (tdcr_counterpart). */
typedef struct tdcr_counterpart_info {
  int found;        /* 1: out holds the counterpart; 0: the sequence has no counterpart */
  int start_disk;   /* end disk (0 or n) where the forward sequence starts locking */
  char reason[256]; /* when found == 0: "no counterpart: ..." naming the step */
} tdcr_counterpart_info;

/* Counterpart of a forward sequence under the reversed-order strategy
 * (paper VI-B): the same shape through locks engaged from the other end.
 *
 * Form required of fwd (k = n_step steps, locks L_1..L_k):
 *   - L_1 = {a_1} with a_1 an end disk, 0 or n;
 *   - L_{i+1} = L_i plus one new disk a_{i+1}, the a_i moving strictly
 *     inward: 0 = a_1 < a_2 < ... < a_k < n, or n = a_1 > ... > a_k > 0;
 *   - the robot has a mechanism at the opposite end (n, resp. 0);
 *   - every step has the same gravity;
 *   - only the last step may carry external loads.
 * The counterpart (k steps) locks from the opposite end e' inward, in the
 * reversed order of the a_i, with the tensions reversed:
 *   step 1: {e'} with t_k;  step j >= 2: {a_{k-j+2}, .., a_k, e'} with t_{k-j+1}
 * e.g. {({0},t1), ({0,d},t2)} <-> {({n},t2), ({d,n},t1)}. Region
 * [a_i, a_{i+1}] (a_{k+1} = e') is bent by t_i in both sequences: in the
 * forward one while it is the free part, in the counterpart as the distal
 * end of the free part, before it is locked. Loads of the last forward step
 * stay on the last counterpart step: they belong to the final scene, whose
 * compliance is compared. Loads on an earlier step have no counterpart: a
 * load's moment reaches every portion proximal to it, so moving it with
 * its tension would not reproduce the shape, and keeping it in place would
 * change the step it shapes. Gravity is kept on every step. Lines of the
 * counterpart steps are those of the forward steps whose tensions they carry.
 *
 * out has room for n_step steps. Returns TDCR_OK (info->found tells whether
 * out was filled; otherwise info->reason says why not) or TDCR_EINVAL for
 * bad arguments (n_step < 1, steps with invalid lock lists; message in
 * info->reason). Nullable: nothing. */
tdcr_status tdcr_counterpart(const tdcr_robot* r, const tdcr_step* fwd, int n_step, tdcr_step* out,
                             tdcr_counterpart_info* info);

/* Result of running one sequence from the straight start. */
typedef struct tdcr_run_result {
  tdcr_status status;       /* of the first failing step, or TDCR_OK */
  int failed_step;          /* 0-based index of that step, -1 if all converged */
  int converged;            /* 1 if every step converged */
  double residual;          /* final residual of the last solve, N*m */
  double C[36];             /* compliance at the final equilibrium (when converged) */
  tdcr_cmi cmi;             /* its CMI */
  double tip[3];            /* final tip position, m, base frame */
  double time_solve_s;      /* wall time of all the solves, s */
  double time_compliance_s; /* wall time of tdcr_compliance + tdcr_cmi_compute, s */
} tdcr_run_result;

/* Reset d, solve the steps in order, then compute C and the CMI at the final
 * equilibrium. A non-converged step ends the run (its status is in
 * res->status; d is at the last converged equilibrium). Returns res->status. */
tdcr_status tdcr_run_sequence(const tdcr_robot* r, tdcr_data* d, tdcr_compliance_work* w,
                              const tdcr_step* steps, int n_step, tdcr_run_result* res);

/* Forward sequence against its counterpart. */
typedef struct tdcr_pair_result {
  tdcr_counterpart_info info;
  tdcr_run_result fwd;      /* the given sequence */
  tdcr_run_result rev;      /* its counterpart (valid when info.found) */
  double max_disk_diff;     /* max over disks of |O_i(fwd) - O_i(rev)|, m */
  double max_disk_diff_pct; /* the same, % of robot length */
  int max_disk;             /* disk where it occurs */
} tdcr_pair_result;

/* Run fwd, build its counterpart, run it, compare the final shapes.
 * d and w belong to r. Returns TDCR_OK when both runs converged;
 * the status of a failed run (res tells which); TDCR_EINVAL from
 * tdcr_counterpart, or when there is no counterpart (res->info.found = 0
 * and res->info.reason says why; res->fwd is still filled). */
tdcr_status tdcr_evaluate_pair(const tdcr_robot* r, tdcr_data* d, tdcr_compliance_work* w,
                               const tdcr_step* fwd, int n_step, tdcr_pair_result* res);

/* Tension that bends a straight robot by about 90 degrees (paper VI-C):
 * tau = pi / (2 l r_d) E (I_c + n_b I_b), N. */
double tdcr_tau_quarter(const tdcr_robot* r);

/* ------------------------------------------------------------ sweeps */

/* A sweep: cases (lock sequences whose disks are written with the symbols
 * d and n) run over a grid of parameters (d, tension_scale, youngs_modulus,
 * length, disks, friction, pretension). File format: configs/sweeps/README.md;
 * the paper's study is configs/sweeps/fig7.yaml. */
typedef struct tdcr_sweep tdcr_sweep;

/* Read a sweep file (with the model's tdcr_ydoc reader) and the robot file
 * it names (resolved relative to the sweep file; the key is optional).
 * Caller owns the result (tdcr_sweep_destroy). Returns NULL with
 * "FILE:LINE:COL: PATH: message" in err. Nullable: err. */
tdcr_sweep* tdcr_sweep_load(const char* path, char* err, size_t err_sz);

/* Same, from a string; name is used in messages and its directory resolves
 * the robot path. Nullable: name ("<string>"), err. */
tdcr_sweep* tdcr_sweep_load_string(const char* yaml, const char* name, char* err, size_t err_sz);

/* Nullable: s. */
void tdcr_sweep_destroy(tdcr_sweep* s);

/* Robot file named by the sweep (resolved path), and the robot loaded from
 * it; NULL when the sweep names none. Both owned by s. */
const char* tdcr_sweep_robot_path(const tdcr_sweep* s);
const tdcr_robot* tdcr_sweep_robot(const tdcr_sweep* s);

/* Number of runs (rows) the sweep makes on base robot robot (NULL: the
 * sweep's robot), or -1 when there is no robot or more than
 * TDCR_SWEEP_MAX_RUNS. */
int tdcr_sweep_n_run(const tdcr_sweep* s, const tdcr_robot* robot);

/* The most runs tdcr_sweep_run makes (its rows are kept: about 0.6 kB each). */
#define TDCR_SWEEP_MAX_RUNS 1000000

/* The size of a sweep, known before it runs (tdcr_sweep_estimate), so a
 * caller can refuse one that is too big. The work of one solved step grows
 * with the square of the run's disks n (the dense Jacobian of its 3n
 * unknowns and the compliance's linear solves); work counts n^2 per step. */
typedef struct tdcr_sweep_size {
  double runs;    /* runs (rows), exact */
  double work;    /* sum over runs and their steps of n^2, disk^2-steps */
  int max_disks;  /* disks of the largest run's robot */
  double seconds; /* estimated solve time: work x 1.5e-6 s (measured, release build,
                     non-planar steps; planar scenes solve about 3 times faster) */
  double bytes;   /* estimated peak memory: the rows kept (runs x sizeof(tdcr_sweep_row))
                     plus the largest run's model (640 bytes x n^2, measured) */
  int line, col;  /* where the grid: key is (1, 1 without one), for messages */
} tdcr_sweep_size;

/* The size of s on base robot robot (NULL: the sweep's). Counts without
 * running anything: the cost is one pass over the cases for each value of
 * disks. Returns TDCR_OK, or TDCR_EINVAL when there is no robot. */
tdcr_status tdcr_sweep_estimate(const tdcr_sweep* s, const tdcr_robot* robot, tdcr_sweep_size* out);

/* The CMI a sweep chart plots; tdcr_sweep_chart_cmi gives the one the
 * file's chart: section asks for (default TDCR_CMI6_SI). */
typedef enum tdcr_cmi_kind {
  TDCR_CMI6_SI = 0, /* log10(cmi6), rad^3/N^6 */
  TDCR_CMI6_MM,     /* log10(cmi6) in (mm, N, N*mm, rad), rad^3/N^6 */
  TDCR_CMI3_SI,     /* log10(cmi3), m^3/N^3 */
  TDCR_CMI3_MM      /* log10(cmi3), mm^3/N^3 */
} tdcr_cmi_kind;
tdcr_cmi_kind tdcr_sweep_chart_cmi(const tdcr_sweep* s);

#define TDCR_SWEEP_MAX_VARS 8

/* One run of a sweep. Strings point into the sweep (valid while it lives). */
typedef struct tdcr_sweep_row {
  int index;                       /* 0-based run index */
  int case_index;                  /* 0-based index of the case */
  const char* case_name;           /* the case's name */
  const char* configuration;       /* its configuration label ("1", "2", "unlocked", ...) */
  const char* shape;               /* its shape label ("C", "S", ...) */
  int d;                           /* the lock disk d, or -1 if the case does not use d */
  int n_var;                       /* grid variables other than d (same for every row) */
  double var[TDCR_SWEEP_MAX_VARS]; /* their values, in SI (names: tdcr_sweep_var_name) */
  double tau;                      /* tension unit of this run, N (tau of the run's robot, or 1) */
  int n_disk;                      /* disks of the run's robot */
  double length;                   /* length of the run's robot, m */
  tdcr_status status;              /* TDCR_OK, or why the run failed */
  int converged;                   /* 1 if every step converged */
  int failed_step;                 /* 0-based, -1 if none */
  double residual;                 /* final residual, N*m */
  double C[36];                    /* compliance (valid when converged) */
  tdcr_cmi cmi;                    /* (valid when converged; NaN otherwise) */
  double tip[3];                   /* final tip position, m (NaN when not converged) */
  double time_s;                   /* wall time of the run (solves + compliance), s */
} tdcr_sweep_row;

/* Name of grid variable i of the rows (e.g. "tension_scale",
 * "youngs_modulus"), or NULL when out of range. */
const char* tdcr_sweep_var_name(const tdcr_sweep* s, int i);

/* 1-based line and column of case i in the sweep file (messages about its
 * runs); 0 and 0 when out of range. */
void tdcr_sweep_case_pos(const tdcr_sweep* s, int i, int* line, int* col);

/* Called after each run; done = runs finished (1..total). The library never
 * prints: progress output is the caller's. Return nonzero to stop the sweep
 * early (tdcr_sweep_run then returns TDCR_OK with fewer rows). */
typedef int (*tdcr_sweep_progress)(void* user, int done, int total, const tdcr_sweep_row* row);

typedef struct tdcr_sweep_result {
  const tdcr_sweep* sweep; /* the sweep (not owned) */
  int n_row;
  tdcr_sweep_row* row; /* (n_row) */
  int n_failed;        /* rows that did not converge */
  double time_s;       /* wall time of the whole sweep, s */
} tdcr_sweep_result;

/* Run every case at every grid point, in the order of
 * configs/sweeps/README.md. robot: the base robot (not changed); NULL uses
 * the sweep's (error if it names none). Each run builds its own robot from
 * the base: grid values applied, mechanisms exactly on the disks its case
 * engages. A run that does not converge is a row with converged = 0, not an
 * error. On success *out is new (caller owns, tdcr_sweep_result_destroy);
 * on failure *out is NULL. Returns TDCR_OK; TDCR_EINVAL ("FILE:LINE:COL:
 * case 'name' at d = 5: lock disk 20 is not in 0..16", tension count,
 * rejected robot edit, no robot, more than TDCR_SWEEP_MAX_RUNS runs);
 * TDCR_ENOMEM. Nullable: robot, progress, user, err. */
tdcr_status tdcr_sweep_run(const tdcr_sweep* s, const tdcr_robot* robot,
                           tdcr_sweep_progress progress, void* user, tdcr_sweep_result** out,
                           char* err, size_t err_sz);

/* Nullable: res. */
void tdcr_sweep_result_destroy(tdcr_sweep_result* res);

/* Write the rows as CSV (header line, then one line per row; columns in
 * configs/sweeps/README.md). Returns TDCR_OK or TDCR_EIO (write failed). */
tdcr_status tdcr_sweep_write_csv(const tdcr_sweep_result* res, FILE* f);

/* Parse "cmi6_si", "cmi6_mm", "cmi3_si", "cmi3_mm". Returns 0, or -1. */
int tdcr_cmi_kind_parse(const char* name, tdcr_cmi_kind* kind);

/* Title the file's chart: section gives, or NULL (owned by s). */
const char* tdcr_sweep_chart_title(const tdcr_sweep* s);

/* Grid points of the variables other than d (1 when there are none). */
int tdcr_sweep_n_point(const tdcr_sweep* s);

/* Charts of sweeps (PNG, SVG) are drawn by the draw library
 * (planner/draw/tdcr_draw.h), so that this one needs no cairo. */

#ifdef __cplusplus
}
#endif

#endif /* TDCR_STIFFNESS_H */
