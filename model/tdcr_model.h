/* tdcr_model.h: public API of the static model of a tendon-driven continuum
 * robot (TDCR) with rod-based locking.
 *
 * The model is the one of "Modeling and Analysis of Tendon-driven Continuum
 * Robots for Rod-based Locking" (sections III-IV): piecewise constant
 * curvature with twist, partially constrained tendons with capstan friction,
 * disk weights, external loads, and locked portions held by backbone-length
 * constraints with internal moments. Units are SI everywhere (m, N, kg, rad,
 * Pa); frames and numbering follow docs/conventions.md.
 *
 * Pattern (as MuJoCo's mjModel/mjData): a tdcr_robot is a const description
 * built by the loader; a tdcr_data is made from it and holds all mutable state
 * and all working memory, so a solve never allocates. One tdcr_data per
 * thread; the robot may be shared.
 *
 * GSL's error handler is process-global: the library never installs one.
 * Programs using this library should call tdcr_gsl_error_handler_off() (or
 * gsl_set_error_handler_off()) once at start-up, or GSL's default handler
 * may abort the process.
 */
#ifndef TDCR_MODEL_H
#define TDCR_MODEL_H

#include <stdarg.h>
#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* ---------------------------------------------------------------- status */

typedef enum tdcr_status {
  TDCR_OK = 0,
  TDCR_EINVAL,   /* bad argument or bad input value */
  TDCR_ENOMEM,   /* allocation failed */
  TDCR_EIO,      /* file could not be read or written */
  TDCR_EPARSE,   /* malformed input file (message has FILE:LINE:COL) */
  TDCR_ENOCONV,  /* a solve did not reach its tolerance */
  TDCR_ENUMERIC, /* NaN/Inf or a singular system */
  TDCR_ENOPLAN   /* the planner found no plan */
} tdcr_status;

/* Name of a status code. Returns a static string (never NULL). */
const char* tdcr_status_str(tdcr_status s);

/* Write the printf-style message into err and return s, so that a failure
 * is one line: `return tdcr_errf(TDCR_EINVAL, err, err_sz, "...", ...)`.
 * Nothing is written when err is NULL or err_sz is 0. Nullable: err. */
#if defined(__GNUC__)
__attribute__((format(printf, 4, 5)))
#endif
tdcr_status
tdcr_errf(tdcr_status s, char* err, size_t err_sz, const char* fmt, ...);

/* va_list version of tdcr_errf. */
tdcr_status tdcr_verrf(tdcr_status s, char* err, size_t err_sz, const char* fmt, va_list ap);

/* "Did you mean ...?" (model/suggest.c). tdcr_edit_distance: the
 * Damerau-Levenshtein distance of a and b (optimal string alignment: an
 * insertion, deletion, substitution or swap of two adjacent characters
 * counts 1; case-sensitive), INT_MAX when either is longer than
 * TDCR_SUGGEST_MAX_LEN. tdcr_nearest_word: the word of words[0..n_words-1]
 * (n_words < 0: up to a NULL entry) nearest to typed, when it is within
 * TDCR_SUGGEST_MAX_EDITS edits and no more than half the longer name; the
 * first of equally near ones; NULL when none is that near. Returns a
 * pointer into words. */
#define TDCR_SUGGEST_MAX_EDITS 2
#define TDCR_SUGGEST_MAX_LEN 128
int tdcr_edit_distance(const char* a, const char* b);
const char* tdcr_nearest_word(const char* typed, const char* const* words, int n_words);

/* Turn GSL's process-global error handler off (gsl_set_error_handler_off),
 * so that GSL reports errors by status, which the library maps to
 * tdcr_status. Call once at start-up; for programs (and Python) that do not
 * link GSL themselves. The library never calls it on its own. */
void tdcr_gsl_error_handler_off(void);

/* ----------------------------------------------------------------- sizes */

#define TDCR_MAX_TENDONS 16
#define TDCR_MAX_BACKBONES 16
#define TDCR_MAX_LOCKS 64 /* mechanisms on one robot */
#define TDCR_MAX_DISKS 512

/* --------------------------------------------------------- robot (const) */

/* Where the moment of a subsegment's own rods is taken (robot file key
 * `formulation`). PAPER (the default) is eqs. (10) and (14) as printed: the
 * torsional moment GJ eps acts about the subsegment's distal tangent and a
 * locked portion's internal moment is constant in each locked subsegment's
 * distal frame, rotated into frame j-1 by T_j^{j-1}. BASE_CUT evaluates both
 * at the base cross-section of the subsegment, where the moment balance is
 * taken (torsion about the proximal z, internal moment unrotated in frame
 * j-1). Both use the partially constrained tendon force. See statics.c. */
typedef enum tdcr_formulation { TDCR_FORM_PAPER = 0, TDCR_FORM_BASE_CUT = 1 } tdcr_formulation;

/* How a locked portion holds (robot file key `locks.model`). RIGID (the
 * default) is the paper's: inextensible rods, so the locked lengths are
 * exact constraints and a fully locked robot is rigid. ELASTIC (an option)
 * lets the clamped rods stretch: each rod is a spring of stiffness
 * 1 / (L_portion / (E A_rod) + 2 / clamp_stiffness), so the portion's
 * bending-angle vector resists with K_b = k r_bb^2 sum_k u_k u_k^T (the
 * parallel-axis stiffness of the rods about the centre line), and its twist
 * with torsion_rigidity / L_portion (the lock's own hold; at first order
 * the rods' axial stiffness does not resist twist, see statics.c). */
typedef enum tdcr_lock_model { TDCR_LOCK_RIGID = 0, TDCR_LOCK_ELASTIC = 1 } tdcr_lock_model;

typedef struct tdcr_robot {
  int n_disk;     /* n: number of subsegments; disks are 0 (base) .. n (tip) */
  int n_tendon;   /* number of tendons (<= TDCR_MAX_TENDONS) */
  int n_backbone; /* number of passive backbones (<= TDCR_MAX_BACKBONES) */
  int n_lock;     /* number of locking mechanisms (<= TDCR_MAX_LOCKS) */

  double length;           /* backbone length l, m */
  double seg_length;       /* subsegment length l/n, m */
  double youngs;           /* Young's modulus E, Pa */
  double shear;            /* shear modulus G, Pa */
  double r_central;        /* central backbone outer radius, m */
  double r_central_in;     /* central backbone inner radius (tube), m */
  double r_backbone;       /* passive backbone rod radius, m */
  double pitch_backbone;   /* passive backbone pitch radius r_bb, m */
  double pitch_tendon;     /* tendon hole pitch radius r_d, m */
  double disk_radius;      /* disk outer radius (for collision), m */
  double friction;         /* capstan coefficient mu between tendon and hole, 1 */
  double pretension;       /* tension added to every tendon in every step, N */
  double lock_mass;        /* mass of each locking mechanism, kg */
  double holding_moment;   /* lock holding capacity, N*m; <= 0 means unlimited */
  int formulation;         /* tdcr_formulation: which form of eqs. (10) and (14) */
  int lock_model;          /* tdcr_lock_model: rigid (paper) or elastic locked portions */
  double clamp_stiffness;  /* elastic: axial stiffness of one clamp on one rod, N/m;
                              <= 0: a rigid clamp */
  double torsion_rigidity; /* elastic: the lock's hold against twist of a locked
                              portion, N*m^2 (stiffness value / L_portion); >= 0 */
  double tendon_stiffness; /* axial stiffness E*A of each tendon, N (robot file key
                              tendons.axial_stiffness); <= 0: inextensible (the default).
                              A tendon's displacement is its path-length change plus its
                              stretch sum_i T_i l_i / EA (docs/displacement.md) */

  /* rotation (alpha, beta, gamma) of measured data about the fixed x, y, z
   * axes, rad: a measured p is compared with the model after
   * Rz(gamma) Ry(beta) Rx(alpha) p (docs/conventions.md, Measurements); zeros
   * unless the file has base_rotation_deg. The model never uses it. */
  double base_rotation[3];

  /* where the model stops being valid (CONVENTIONS.md; docs/validity.md):
   * robot file keys material: and disk_thickness: */
  char material[24];     /* "nitinol" (default), "spring_steel" or "custom" */
  double strain_limit;   /* elastic limit of the rods' bending strain r |kappa|, 1
                            (nitinol 0.04, spring_steel 0.005; <= 0: not checked) */
  double disk_thickness; /* along the backbone, m (default 0) */

  double* disk_mass;      /* mass of each disk without mechanism, kg (n_disk+1; [0] unused);
                             a disk with a mechanism also carries lock_mass */
  double* tendon_angle;   /* tendon hole angle psi_t, rad (n_tendon) */
  int* tendon_end;        /* disk where each tendon terminates, 1..n (n_tendon) */
  double* backbone_angle; /* passive backbone angle psi_b, rad (n_backbone) */
  int* lock_disk;         /* disks carrying a mechanism, ascending (n_lock) */

  /* derived by tdcr_robot_finalize() */
  double EI_c; /* E * I of the central backbone, N*m^2 */
  double EI_b; /* E * I of one passive backbone, N*m^2 */
  double GJ;   /* G * (J_c + sum J_b), N*m^2 */
  double EA_b; /* E * A of one passive backbone, N */

  char* path; /* file the robot was loaded from, or NULL */
} tdcr_robot;

/* Read a robot YAML file (format in configs/robots/README.md). Returns a new robot owned by
 * the caller (free with tdcr_robot_destroy), or NULL with a message
 * "FILE:LINE:COL: message" in err. Nullable: err. */
tdcr_robot* tdcr_robot_load(const char* path, char* err, size_t err_sz);

/* Same, from a YAML string; name is used in messages. */
tdcr_robot* tdcr_robot_load_string(const char* yaml, const char* name, char* err, size_t err_sz);

/* Allocate a robot with default paper-like parameters and the given sizes
 * (arrays filled with defaults: tendons evenly spaced from 0, backbones
 * offset by half a spacing, all tendons ending at the tip, no disk mass,
 * locks at 0 and n). Caller owns it. Returns NULL on bad sizes or no memory. */
tdcr_robot* tdcr_robot_create(int n_disk, int n_tendon, int n_backbone, int n_lock);

/* Deep copy; caller owns the result. */
tdcr_robot* tdcr_robot_copy(const tdcr_robot* r);

/* Check values and compute the derived fields (seg_length, EI_c, EI_b, GJ).
 * Returns TDCR_EINVAL with a message on bad values. Nullable: err. */
tdcr_status tdcr_robot_finalize(tdcr_robot* r, char* err, size_t err_sz);

/* Nullable: r. */
void tdcr_robot_destroy(tdcr_robot* r);

/* Set the material values a calibration fits: Young's modulus E (Pa; the
 * shear modulus G is scaled with it, so the file's Poisson ratio or G/E
 * ratio is kept), the capstan friction coefficient (1) and the pretension
 * (N), then re-derive the stiffnesses (tdcr_robot_finalize). A data made
 * from r stays valid (sizes do not change). On TDCR_EINVAL (a value out of
 * range) r is left as it was. Nullable: err. */
tdcr_status tdcr_robot_set_material(tdcr_robot* r, double youngs, double friction,
                                    double pretension, char* err, size_t err_sz);

/* 1 if disk carries a locking mechanism, else 0. */
int tdcr_robot_has_lock(const tdcr_robot* r, int disk);

/* ----------------------------------------------------------- steps, loads */

typedef struct tdcr_load {
  int disk;         /* disk index 1..n the load acts on (at its centre) */
  double force[3];  /* N, base frame */
  double moment[3]; /* N*m, base frame */
} tdcr_load;

#define TDCR_MAX_STEP_LOADS 8

/* What drives the tendons in a step (CONVENTIONS.md, Tendon inputs). */
typedef enum tdcr_input_kind {
  TDCR_INPUT_TENSION = 0,     /* tdcr_step.tension: tensions at the base, N */
  TDCR_INPUT_DISPLACEMENT = 1 /* tdcr_step.displacement: how far each tendon is pulled in, m */
} tdcr_input_kind;

/* One step (D_e, tau_e) of a sequence. Plain value: copy freely. */
typedef struct tdcr_step {
  int n_lock;                       /* engaged mechanisms (>= 1) */
  int lock[TDCR_MAX_LOCKS];         /* engaged disks, strictly ascending */
  double tension[TDCR_MAX_TENDONS]; /* applied tension per tendon at the base, N
                                       (the robot's pretension is added); unused when
                                       input is TDCR_INPUT_DISPLACEMENT */
  int input; /* tdcr_input_kind: tensions (0, the default) or displacements */
  double displacement[TDCR_MAX_TENDONS]; /* displacement input: how far each tendon is pulled
                                            in at the base from where it lies in the straight,
                                            unloaded robot, m (positive: pulled in). The
                                            tensions are solved for; no pretension is added */
  int friction_dir[TDCR_MAX_TENDONS];    /* displacement input, optional: each tendon's friction
                                            direction, +1 loading, -1 unloading (as
                                            tdcr_data.fric_dir), 0 (the default): found by the
                                            solve (docs/displacement.md, "Friction") */
  double gravity[3];                     /* m/s^2, base frame */
  int n_load;
  tdcr_load load[TDCR_MAX_STEP_LOADS];
  int line; /* 1-based line of the step in its file, 0 if none (messages) */
  int col;  /* 1-based column of the step in its file, 0 if none (messages) */
} tdcr_step;

/* A tension path into a step: the applied tensions (N, as tdcr_step.tension:
 * pretension not included) pass through each waypoint in order while the
 * lock set is the step's (its loads and gravity apply from the first
 * waypoint on). The first waypoint is the previous step's tensions (zeros
 * before the first step: the straight start), the last is the step's own.
 * tip holds the tip position the planner recorded at each waypoint (m, base
 * frame; NaN where the file gives none). Filled by the sequence loader (a
 * step's `path:` list) or by the path planner (planner/); the owner frees
 * it with tdcr_path_release. */
typedef struct tdcr_path {
  int n_point;     /* waypoints (>= 2), or 0: no path, the step's tensions apply at once */
  double* tension; /* N, n_point rows of TDCR_MAX_TENDONS values (row-major) */
  double* tip;     /* m, 3 * n_point */
} tdcr_path;

/* Free a path's arrays and zero it. Nullable: p. */
void tdcr_path_release(tdcr_path* p);

/* Which model a sequence asks for (its `model:` key): the paper's PCC model
 * (default) or the Cosserat-rod model (model/cosserat/, tdcr_cosserat.h). */
typedef enum tdcr_model_form {
  TDCR_MODEL_FORM_PCC = 0,
  TDCR_MODEL_FORM_COSSERAT = 1
} tdcr_model_form;

typedef struct tdcr_sequence {
  char* path;        /* sequence file, or NULL */
  char* robot_path;  /* robot file resolved relative to the sequence file */
  double gravity[3]; /* m/s^2, base frame (also copied into every step) */
  int n_step;
  tdcr_step* step;  /* (n_step) */
  tdcr_path* paths; /* (n_step) path into each step (n_point 0 without one), or NULL;
                       owned by the sequence */
  int robot_line;   /* 1-based line:column of the robot: value (messages), 0 if none */
  int robot_col;
  tdcr_robot* robot; /* the file's robot, loaded by the loader when the caller gave none
                        (owned; tdcr_sequence_take_robot), else NULL */
  int model_form;    /* tdcr_model_form of the file's `model:` key (pcc | cosserat) */
} tdcr_sequence;

/* The message for a file named by key of file ref (at line:col, 0: not
 * known) that failed to load with load_err: "REF:LINE:COL: KEY: cannot open
 * FILE: reason" when it cannot be opened, load_err with "(KEY: of
 * REF:LINE:COL)" appended when it is located inside FILE. Into err (always
 * NUL-terminated). Nullable: ref, load_err, err. */
void tdcr_ref_error(char* err, size_t err_sz, const char* ref, int line, int col, const char* key,
                    const char* file, const char* load_err);

/* How much an input file may hold, checked while it is read (every loader;
 * docs/limits.md): list lengths, the size of its YAML tree and a deadline.
 * The defaults keep any file's refusal under a second and 100 MB. */
#define TDCR_DEFAULT_MAX_STEPS 10000     /* steps of a sequence */
#define TDCR_DEFAULT_MAX_WAYPOINTS 10000 /* waypoints of one step's tension path */
#define TDCR_DEFAULT_MAX_OBSTACLES 1000  /* obstacles of a scene */
#define TDCR_DEFAULT_MAX_READINGS 1000   /* readings of a measurements file */
#define TDCR_DEFAULT_MAX_INPUT_MB 64.0   /* bytes read and YAML tree of one file, MB */

typedef struct tdcr_input_limits {
  long max_steps, max_waypoints, max_obstacles, max_readings;
  double max_input_mb;   /* MB (1e6 bytes) */
  double deadline;       /* tdcr_clock_s() by which a file must be read; 0: none */
  const char* time_what; /* what set the deadline, for messages ("--time-limit 5") */
  int cli;               /* 1: messages name lockplan's options (--max-steps ...), 0: the
                            fields (max_steps ...) */
} tdcr_input_limits;

/* The defaults above, no deadline, cli 0. */
void tdcr_input_limits_default(tdcr_input_limits* lim);

/* Read a sequence YAML file in one parse. The robot is the caller's r, or,
 * when r is NULL, the file's own (robot:, resolved relative to the file),
 * loaded here and kept in s->robot; either way the steps are validated
 * against it (tendon count, locks on mechanisms) with their line:column.
 * Without r the file must name its robot. Caller owns the result. Returns
 * NULL with "FILE:LINE:COL: message" in err (a robot file that cannot be
 * loaded is reported at the robot: key). Nullable: r, err. */
tdcr_sequence* tdcr_sequence_load(const char* path, const tdcr_robot* r, char* err, size_t err_sz);
tdcr_sequence* tdcr_sequence_load_string(const char* yaml, const char* name, const tdcr_robot* r,
                                         char* err, size_t err_sz);
/* tdcr_sequence_load with limits (NULL: the defaults). */
tdcr_sequence* tdcr_sequence_load_limited(const char* path, const tdcr_robot* r,
                                          const tdcr_input_limits* lim, char* err, size_t err_sz);
/* Validate steps against a robot (tendon count, locks, tensions).
 * Returns TDCR_EINVAL with a message naming the step line. */
tdcr_status tdcr_sequence_check(const tdcr_sequence* s, const tdcr_robot* r, char* err,
                                size_t err_sz);
/* Nullable: s. */
void tdcr_sequence_destroy(tdcr_sequence* s);

/* The robot the loader loaded (s->robot), now owned by the caller, or NULL
 * when the caller had given one; s keeps pointing to nothing. */
tdcr_robot* tdcr_sequence_take_robot(tdcr_sequence* s);

/* -------------------------------------------------------------- options */

typedef enum tdcr_length_method {
  TDCR_LENGTH_QUADRATURE = 0, /* Gauss-Legendre arc length of the backbone curve */
  TDCR_LENGTH_CHORD = 1       /* eq. (15): sum of w chords per subsegment */
} tdcr_length_method;

typedef enum tdcr_jacobian_kind {
  TDCR_JAC_FD = 0,      /* forward finite differences of the residual */
  TDCR_JAC_ANALYTIC = 1 /* analytic (when available) */
} tdcr_jacobian_kind;

typedef enum tdcr_model_kind {
  TDCR_MODEL_AUTO = 0,  /* the smallest model the scene allows (see solve.c) */
  TDCR_MODEL_FULL = 1,  /* always 3 unknowns per subsegment */
  TDCR_MODEL_PLANAR = 2 /* reported only: 1 unknown per subsegment */
} tdcr_model_kind;

/* Name of a model kind ("auto", "full", "planar"). */
const char* tdcr_model_kind_str(tdcr_model_kind k);

typedef struct tdcr_solve_opts {
  double tol_residual; /* equilibrium residual (inf-norm), N*m */
  int max_iter;        /* iteration cap per attempt */
  int max_halvings;    /* continuation: how often a load step may be halved */
  tdcr_length_method length_method;
  int chord_points; /* w for TDCR_LENGTH_CHORD */
  int quad_points;  /* Gauss-Legendre nodes per subsegment, 2..20 */
  tdcr_jacobian_kind jacobian;
  tdcr_model_kind model; /* TDCR_MODEL_AUTO or TDCR_MODEL_FULL */
} tdcr_solve_opts;

/* Fill with defaults (tol_residual 1e-10 N*m,
 * max_iter 100, max_halvings 12, quadrature with 4 nodes, w = 8). */
void tdcr_solve_opts_default(tdcr_solve_opts* o);

/* ------------------------------------------------------------- data */

/* A locked portion between consecutive engaged disks p < q. */
typedef struct tdcr_portion {
  int p, q;                            /* bounding disks */
  double recorded[TDCR_MAX_BACKBONES]; /* backbone lengths at formation, m */
  double recorded_twist;               /* total twist sum(eps_j l_j) at formation, rad */
  double current[TDCR_MAX_BACKBONES];  /* backbone lengths now, m */
  double target[3];                    /* held values: bending-angle vector recovered from the
                                          recorded lengths (rad, x and y) and total twist (rad) */
  double moment[3];                    /* internal moment M_int (local frame of each locked
                                          subsegment's base: x, y bending, z torsion), N*m */
} tdcr_portion;

/* The part of the data that defines an equilibrium: cheap to save and
 * restore (tdcr_state_save/restore copy it without allocating). */
typedef struct tdcr_state tdcr_state;

typedef struct tdcr_data {
  const tdcr_robot* robot; /* robot this data was made from (not owned) */
  tdcr_solve_opts opts;

  /* --- state (saved/restored by tdcr_state_*) */
  double* q;                        /* (kappa_x, kappa_y, epsilon) per subsegment, 1/m (3*n_disk) */
  int n_engaged;                    /* engaged mechanisms */
  int engaged[TDCR_MAX_LOCKS];      /* engaged disks, ascending */
  int n_portion;                    /* locked portions = n_engaged - 1 (or 0) */
  tdcr_portion* portion;            /* (TDCR_MAX_LOCKS) */
  double tension[TDCR_MAX_TENDONS]; /* tensions of the last equilibrium incl. pretension, N */
  int fric_dir[TDCR_MAX_TENDONS];   /* +1 loading (drops towards tip), -1 unloading */
  double gravity[3];                /* gravity of the last equilibrium, m/s^2 */
  int n_load;
  tdcr_load load[2 * TDCR_MAX_STEP_LOADS]; /* loads of the last equilibrium (twice a
                                              step's: continuation blends two steps) */
  int has_equilibrium;                     /* 1 when q is a converged equilibrium */

  /* --- results of the last solve (valid when converged) */
  int converged;                         /* 1 if the last solve reached its tolerances */
  int iterations;                        /* solver iterations, all attempts */
  int n_eval;                            /* residual evaluations, all attempts */
  int n_jacobian;                        /* Newton's fresh Jacobians, all attempts */
  int n_factor;                          /* Newton's LU factorisations, all attempts */
  tdcr_model_kind model_used;            /* model the last solve used (planar or full) */
  double residual;                       /* final residual inf-norm, N*m */
  double constraint_residual;            /* worst locked-length violation, m (rigid locks;
                                            0 with elastic locks, whose rods stretch by design) */
  double* pos;                           /* disk centres, m (3*(n_disk+1)), base frame */
  double* rot;                           /* disk frames, rows, (9*(n_disk+1)), base frame */
  double displacement[TDCR_MAX_TENDONS]; /* each tendon's displacement at the equilibrium, m:
                                            its path-length change L0 - L (L0 its path in the
                                            straight robot, L the chords between its holes)
                                            plus its stretch (tendon_stiffness); kept with
                                            every equilibrium, whatever drove the step */
  int n_active; /* displacement-driven step: tendons taut (tension solved for); the others
                   were slack, tension exactly 0. Tension-driven: 0 */

  char errmsg[512]; /* message of the last failure */

  void* work; /* internal scratch (solver, buffers); opaque */
} tdcr_data;

/* Make data for a robot: allocates all working memory. The robot must be
 * finalized and outlive the data. Starts straight, unloaded, with no lock
 * engaged (tdcr_solve_step engages locks). Caller owns the result
 * (tdcr_data_destroy). Returns NULL on no memory. */
tdcr_data* tdcr_data_create(const tdcr_robot* r);

/* Nullable: d. */
void tdcr_data_destroy(tdcr_data* d);

/* Back to the straight, unloaded, unlocked start. */
void tdcr_data_reset(const tdcr_robot* r, tdcr_data* d);

/* Snapshot of a data's state. tdcr_state_create allocates one sized for the
 * robot (caller owns; tdcr_state_destroy(NULL) is a no-op); save/restore
 * copy without allocating. Restoring also recomputes the disk frames. A
 * snapshot also keeps the solver's last factorisation (about 8 (N^2 + 16 N)
 * bytes for N = 3n + 3(n_lock - 1)), so a step solved from a restored
 * equilibrium starts with chord steps on it instead of a fresh Jacobian. */
tdcr_state* tdcr_state_create(const tdcr_robot* r);
void tdcr_state_destroy(tdcr_state* s);
void tdcr_state_save(const tdcr_data* d, tdcr_state* s);
void tdcr_state_restore(const tdcr_robot* r, tdcr_data* d, const tdcr_state* s);

/* ---------------------------------------------------------- pipeline */

/* Move the data from its current equilibrium to the equilibrium of step s:
 * engage new locks at the current equilibrium (recording the lengths of each
 * newly formed portion), release locks not in s (merged portions record their
 * current lengths), set the friction direction per tendon from the tension
 * change, then solve. If the direct solve fails, continues from the previous
 * equilibrium by load stepping with step halving.
 * A displacement-driven step (s->input TDCR_INPUT_DISPLACEMENT) solves for
 * the tensions too: each taut tendon's displacement (d->displacement) meets
 * s->displacement, a tendon that would have to push is slack with tension
 * exactly 0 (found by an active-set loop), and each taut tendon's friction
 * direction follows its tension change as in a tension-driven step
 * (docs/displacement.md). Every converged step fills d->displacement.
 * Returns TDCR_OK, TDCR_ENOCONV (d->residual tells how far; d's state is
 * restored to the previous equilibrium and d->converged = 0), TDCR_EINVAL
 * (bad step: message in d->errmsg) or TDCR_ENUMERIC. */
tdcr_status tdcr_solve_step(const tdcr_robot* r, tdcr_data* d, const tdcr_step* s);

/* tdcr_solve_step with Newton's method started from guess, an equilibrium
 * of the same locks reached with nearby inputs (in a search: the step just
 * solved from a nearby previous equilibrium or with nearby tensions), and
 * with the factorisation kept in it. The step itself is tdcr_solve_step's:
 * locks engage, portions record and friction directions follow from d's
 * current equilibrium; only the starting point differs, so the result is
 * the same equilibrium to the solve's tolerance where that equilibrium is
 * unique (in a search, a sixth of the LU factorisations: see
 * docs/library.md). A guess with other engaged locks, or of a
 * displacement-driven step, is not used; when the solve from it fails, the
 * step is solved as tdcr_solve_step solves it. Nullable: guess. */
tdcr_status tdcr_solve_step_from(const tdcr_robot* r, tdcr_data* d, const tdcr_step* s,
                                 const tdcr_state* guess);

/* Check a step against robot r as tdcr_solve_step does before solving:
 * locks on mechanisms and ascending, the input kind, tensions finite and
 * >= 0, displacements finite, friction directions, loads on disks 1..n and
 * finite, gravity finite, and enough non-collinear passive backbones to
 * lock a portion. Returns TDCR_OK or TDCR_EINVAL with the message in err.
 * Nullable: err. */
tdcr_status tdcr_step_check(const tdcr_robot* r, const tdcr_step* s, char* err, size_t err_sz);

/* Recompute disk frames (pos, rot) from d->q. */
void tdcr_forward(const tdcr_robot* r, tdcr_data* d);

/* The rigid motion of everything beyond disk c-1 per unit change of each
 * component a (kappa_x, kappa_y, epsilon) of subsegment c (1..n_disk), at
 * d's configuration with its frames current (tdcr_forward): disk i >= c
 * moves by dO_i = v_a + w_a x (O_i - O_c) and turns by dR_i = [w_a]x R_i;
 * disks < c do not move. w, v: base frame, row a = component a (rad per
 * 1/m and m per 1/m). Exact; the kinematic Jacobian of any point or frame
 * on the robot follows in O(1) per subsegment. */
void tdcr_subsegment_motion(const tdcr_robot* r, const tdcr_data* d, int c, double w[9],
                            double v[9]);

/* Number of unknowns of the current lock set: 3*n + 3*n_portion (the taut
 * tendons' tensions follow while a displacement-driven step is solved). */
int tdcr_n_unknown(const tdcr_robot* r, const tdcr_data* d);

/* Residual of the current lock set and loads at unknowns x (size
 * tdcr_n_unknown; x = q followed by the portions' moments). f gets the
 * residual (same size): moment rows in N*m, constraint rows scaled to N*m.
 * Uses d's engaged locks, tensions, friction direction, gravity and loads. */
tdcr_status tdcr_residual(const tdcr_robot* r, tdcr_data* d, const double* x, double* f);

/* Linearisation at the current equilibrium for compliance and planning.
 * J: d(residual)/d(unknowns), row-major N x N (N = tdcr_n_unknown).
 * B: d(residual)/d(wrench at disk), N x 6 (force then moment, base frame).
 * P: d(pose of disk)/d(unknowns), 6 x N: position (m) then rotation vector
 *    (rad, base frame). Nullable: J, B, P (skipped). */
tdcr_status tdcr_linearize(const tdcr_robot* r, tdcr_data* d, int disk, double* J, double* B,
                           double* P);

/* Backbone lengths of the passive backbones between disks p < q at the
 * current configuration, m (n_backbone values into len). */
void tdcr_backbone_lengths(const tdcr_robot* r, tdcr_data* d, int p, int q, double* len);

/* What a locked portion between disks p < q holds, at d's current
 * configuration: c[0], c[1] the bending-angle vector recovered from the
 * passive backbones' lengths (rad, disk frames) and c[2] the total twist
 * sum(eps_j l_j) (rad): the targets a portion formed here records
 * (tdcr_portion.target). dcdq (nullable): their derivative with respect to
 * the curvatures q, 3 x 3n row-major, zero outside subsegments p+1..q
 * (the planner chains it through the steps of a sequence). */
void tdcr_portion_measure(const tdcr_robot* r, tdcr_data* d, int p, int q, double c[3],
                          double* dcdq);

/* The derivative of locked portion p's three residual rows (rows 3n + 3p ..
 * of tdcr_residual) with respect to its held values d->portion[p].target,
 * row-major 3 x 3; no other row depends on them. The rows are linear in the
 * targets (rigid: (c - target) scaled to N*m; elastic: the springs), so
 * this is exact. */
void tdcr_portion_target_jacobian(const tdcr_robot* r, const tdcr_data* d, int p, double B[9]);

/* The generic YAML tree reader the loaders use is in tdcr_yaml.h. */

/* ------------------------------------------- where the model is valid */

/* Default elastic limits of the bending strain r |kappa| per material
 * (robot file key material:, docs/validity.md with sources): superelastic
 * NiTi recovers 6-8 %, designs keep to about 4 %; spring steel yields at
 * 0.5-0.9 %, the lower end is taken. */
#define TDCR_STRAIN_NITINOL 0.04
#define TDCR_STRAIN_SPRING_STEEL 0.005

/* The model's assumptions checked on an equilibrium (CONVENTIONS.md,
 * "Where the model stops being valid"). */
typedef struct tdcr_validity {
  double strain_central;                     /* largest r_c |kappa_j| of the central
                                                backbone over subsegments j, 1 */
  int central_at;                            /* its subsegment, 1..n */
  double strain_passive[TDCR_MAX_BACKBONES]; /* largest r_b |kappa_jk| of each passive
                                                backbone k (kappa_jk: eq. 12), 1 */
  int passive_at[TDCR_MAX_BACKBONES];        /* their subsegments, 1..n */
  double strain_max;                         /* the largest of all, 1 */
  int strain_rod;                            /* of strain_max: -1 central, else backbone k */
  int strain_at;                             /* of strain_max: subsegment 1..n */
  double strain_limit;                       /* the robot's (<= 0: not checked) */
  int over_strain;                           /* strain_max > strain_limit > 0 */
  int n_below;                               /* disks 1..n with centre z < 0 (base frame) */
  int lowest;                                /* the disk 1..n with the lowest centre */
  double z_min;                              /* its z, m */
  int n_overlap;                             /* disk pairs that overlap (see validity.c) */
  int overlap_i, overlap_j;                  /* the first such pair, i < j */
  double overlap_distance;                   /* their centres' distance, m */
  int valid;                                 /* 1 when every check passed */
} tdcr_validity;

/* Check the equilibrium in d (its q and disk frames current, as after
 * tdcr_solve_step) against the model's assumptions: the bending strain of
 * every backbone against r->strain_limit, disk centres below the base plane
 * (z < 0), and disks that overlap: adjacent disks whose centres are closer
 * than r->disk_thickness, or any two disks whose mid-plane discs (radius
 * r->disk_radius) intersect. Fills *out. Returns TDCR_OK, or TDCR_ENUMERIC
 * when the configuration is not finite. */
tdcr_status tdcr_validity_check(const tdcr_robot* r, const tdcr_data* d, tdcr_validity* out);

/* Warning k (0-based) of v as one line with its figure into buf (always
 * NUL-terminated; nothing when k is out of range). Returns the number of
 * warnings v carries (0 when valid). Nullable: buf. */
int tdcr_validity_warning(const tdcr_robot* r, const tdcr_validity* v, int k, char* buf, size_t sz);

/* ------------------------------------------------- backbone curve points */

/* The transform of an arc of length s with configuration
 * k = (kappa_x, kappa_y, epsilon) (1/m): end point p (m, eq. 3) and frame R
 * (rows, eq. 4 with twist), in the frame of the arc's base disk. Finite and
 * smooth as kappa -> 0. Nullable: R. */
void tdcr_arc_local(const double k[3], double s, double p[3], double R[9]);

/* The point p (m, base frame) and frame R (rows) of the backbone at arc
 * length s (0..r->seg_length, m) inside subsegment j (1..n) of the
 * configuration q (3n, as tdcr_data.q) whose disk frames are pos, rot (as
 * tdcr_data.pos, .rot, consistent with q). s = seg_length gives disk j.
 * Nullable: R. */
void tdcr_arc_point(const tdcr_robot* r, const double* q, const double* pos, const double* rot,
                    int j, double s, double p[3], double R[9]);

#ifdef __cplusplus
}
#endif

#endif /* TDCR_MODEL_H */
