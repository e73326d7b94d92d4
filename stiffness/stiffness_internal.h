/* stiffness_internal.h: helpers shared by the files of stiffness/ (never
 * included from another module).
 *
 * File order (each file uses only the ones above it; no cycles):
 *   compliance.c  C = -P J^-1 B (tdcr_math.h's LU) and its finite-difference check
 *   cmi.c         CMI and principal compliances (GSL's Jacobi SVD); CMI kind names
 *   sweep_file.c  sweep files (tdcr_yaml.h)
 *   strategy.c    reversed-order counterparts, sequence runs and pairs
 *   sweep.c       running a sweep's grid, CSV
 * Charts (cairo) are the draw library's: planner/draw/.
 */
#ifndef TDCR_STIFFNESS_INTERNAL_H
#define TDCR_STIFFNESS_INTERNAL_H

#include <stddef.h>

#include "tdcr_stiffness.h"
#include "tdcr_math.h"
#include "tdcr_yaml.h"
#include "tdcr_clock.h"

/* Scratch of the compliance computations, sized from the robot at creation
 * (largest unknown count N_max = 3n + 3 (n_lock - 1)). */
struct tdcr_compliance_work {
  const tdcr_robot* robot; /* robot it was made for (not owned) */
  int n_max;               /* largest unknown count */
  double* J;               /* residual Jacobian, then its LU factors (N_max^2) */
  double* B;               /* d(residual)/d(tip wrench) (N_max x 6) */
  double *J0, *B0;         /* copies of J and B for the floor's probe (tdcr_compliance_cmi) */
  double* P;               /* d(tip pose)/d(unknowns) (6 x N_max) */
  double* x;               /* one solve J x = b (N_max) */
  int* perm;               /* LU row swaps: row k <-> perm[k] (N_max) */
  tdcr_state* state;       /* snapshot for the finite-difference path */
  double* pos;             /* disk centres of a reference shape (3(n+1)) */
};

/* tdcr_compliance and tdcr_compliance_floor on one linearisation of d's
 * equilibrium: C and dC are those of the two calls, bit for bit. */
tdcr_status stiffness_compliance_and_floor(const tdcr_robot* r, tdcr_data* d,
                                           tdcr_compliance_work* w, double C[36], double dC[36]);

/* Map a GSL status to a tdcr_status (the one place this is done). */
tdcr_status stiffness_gsl_status(int gsl_status);

/* ------------------------------------------------------------ sweeps */

#define SWEEP_MAX_VALUES 1024 /* values of one grid variable */
#define SWEEP_MAX_RUNS TDCR_SWEEP_MAX_RUNS

/* A disk written in a sweep file: an integer, or d or n plus an offset. */
typedef enum sweep_base { SWEEP_CONST = 0, SWEEP_D, SWEEP_N } sweep_base;
typedef struct sweep_expr {
  sweep_base base;
  int offset; /* the integer itself for SWEEP_CONST */
} sweep_expr;

/* A position in the sweep file (1-based), for the messages of a run. */
typedef struct sweep_pos {
  int line, col;
} sweep_pos;

typedef struct sweep_load {
  sweep_expr disk;
  double force[3];  /* N, base frame */
  double moment[3]; /* N*m, base frame */
  sweep_pos at;     /* of its disk: key */
} sweep_load;

typedef struct sweep_step {
  int n_lock;
  sweep_expr lock[TDCR_MAX_LOCKS];
  int n_tension;
  double tension[TDCR_MAX_TENDONS]; /* in the sweep's tension unit */
  int n_load;
  sweep_load load[TDCR_MAX_STEP_LOADS];
  int line;                          /* 1-based line in the sweep file */
  sweep_pos at;                      /* of the step */
  sweep_pos lock_at[TDCR_MAX_LOCKS]; /* of each lock disk */
  sweep_pos tension_at;              /* of its tension: list */
} sweep_step;

typedef struct sweep_case {
  char* name;
  char* configuration;
  char* shape;
  int uses_d; /* some lock or load disk refers to d */
  int n_step;
  sweep_step* step; /* (n_step) */
  int line;
  sweep_pos at; /* of the case */
} sweep_case;

/* Grid variables other than d: what they change in a run. */
typedef enum sweep_var_kind {
  SWEEP_TENSION_SCALE = 0, /* multiplies every tension, 1 */
  SWEEP_YOUNGS,            /* Young's modulus, Pa (shear modulus scaled with it) */
  SWEEP_LENGTH,            /* robot length, m */
  SWEEP_DISKS,             /* number of subsegments n */
  SWEEP_FRICTION,          /* capstan coefficient, 1 */
  SWEEP_PRETENSION         /* pretension, N */
} sweep_var_kind;

typedef struct sweep_var {
  sweep_var_kind kind;
  const char* name; /* static string */
  int n;
  double* val;  /* (n), SI */
  sweep_pos at; /* of its grid key's value */
} sweep_var;

struct tdcr_sweep {
  char* path;        /* sweep file (or string name) */
  char* name;        /* the file's name: key, or NULL */
  char* robot_path;  /* resolved robot path, or NULL */
  tdcr_robot* robot; /* loaded robot, or NULL */
  int tension_tau;   /* 1: tensions are multiples of tdcr_tau_quarter; 0: N */
  double gravity[3]; /* m/s^2, base frame, every step */
  /* d: a list of disk expressions, or a range from..to by step */
  int has_d;
  int d_range;
  sweep_expr d_from, d_to;
  int d_step;
  int n_d_list;
  sweep_expr* d_list; /* (n_d_list) */
  int n_var;
  sweep_var var[TDCR_SWEEP_MAX_VARS]; /* in file order; the first varies slowest */
  int n_case;
  sweep_case* cases; /* (n_case) */
  char* chart_title; /* or NULL */
  tdcr_cmi_kind chart_cmi;
  int grid_line, grid_col; /* 1-based position of grid: (run-cap messages), 0 if none */
};

/* Value of a disk expression for lock disk d and tip disk n. */
int sweep_eval(sweep_expr e, int d, int n);

/* Values of d for a robot of n disks into out (room for max); returns the
 * count, or -1 when there are more than max. */
int sweep_d_values(const tdcr_sweep* s, int n, int* out, int max);

/* Number of grid points of the variables other than d. */
int sweep_n_points(const tdcr_sweep* s);

/* Values of grid point k (0 .. sweep_n_points-1) of the variables other
 * than d, first variable slowest, into val (s->n_var). */
void sweep_point(const tdcr_sweep* s, int k, double* val);

#endif
