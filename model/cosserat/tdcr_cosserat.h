/* tdcr_cosserat.h: a static Cosserat-rod model of the same robot as the
 * paper's PCC model (tdcr_model.h), after Rucker & Webster 2011, "Statics
 * and dynamics of continuum robots with general tendon routing and external
 * loading".
 *
 * The central backbone is a Kirchhoff rod (inextensible, unshearable; an
 * option adds shear and extension), bent and twisted with the stiffness of
 * the central rod and the sliding passive backbones (eq. 12's offset
 * curvature included, as in the PCC model). Tendons either pass through the
 * disks (TDCR_COSSERAT_DISCRETE, the default: straight pieces between holes,
 * point forces at the disks, partially constrained with capstan friction, as
 * the PCC model) or are continuous curves at a fixed offset in the rod's
 * frame (TDCR_COSSERAT_CONTINUOUS, Rucker & Webster's routing, frictionless).
 * Disk and mechanism weights and point loads act at the disk centres. A
 * locked portion holds its passive backbones' lengths: the bending-angle
 * vector they imply and the total twist, with three multipliers per portion
 * (the Cosserat counterpart of eqs. 11-16). Solved by shooting from the base
 * with Newton's method on a forward-sensitivity Jacobian. docs/model-cosserat.md
 * has the equations.
 *
 * The robot, steps and sequences are the PCC model's types; the results
 * (disk centres and frames) have the same form as tdcr_data's, and
 * tdcr_cosserat_export copies them into a tdcr_data so that anything that
 * reads a PCC result can read this one.
 */
#ifndef TDCR_COSSERAT_H
#define TDCR_COSSERAT_H

#include "tdcr_model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* How tendons load the rod. */
typedef enum tdcr_cosserat_tendons {
  TDCR_COSSERAT_DISCRETE = 0,  /* through the disks: straight pieces, point forces at disks */
  TDCR_COSSERAT_CONTINUOUS = 1 /* continuous at a fixed body-frame offset (Rucker & Webster) */
} tdcr_cosserat_tendons;

typedef struct tdcr_cosserat_opts {
  int tendons;              /* tdcr_cosserat_tendons */
  int shear_extension;      /* 1: the rod also shears and stretches (K_se = diag(GA, GA, EA)) */
  int passive_backbones;    /* 1 (default): the passive backbones add their bending and
                               torsional stiffness (eq. 12), as in the PCC model; 0: the
                               central rod alone (a robot without passive backbones) */
  int steps_per_subsegment; /* fixed RK4 steps per subsegment (disk to disk), >= 1 */
  double tol_residual;      /* shooting residual (inf-norm), N*m: tip moment, tip force
                               times the length, constraint rows scaled to N*m */
  int max_iter;             /* Newton iterations per attempt */
  int max_halvings;         /* continuation: how often a load step may be halved */
} tdcr_cosserat_opts;

/* Defaults: discrete tendons, Kirchhoff rod, passive backbones, 2 RK4 steps
 * per subsegment (the tip moves by less than 2e-7 m against 16 steps on the
 * peer's robot and 2e-5 m on Cases 1-3 and the benchmark's random scenes,
 * docs/model-cosserat.md), tol 1e-10 N*m, 50 iterations, 12 halvings. */
void tdcr_cosserat_opts_default(tdcr_cosserat_opts* o);

typedef struct tdcr_cosserat_data {
  const tdcr_robot* robot; /* not owned */
  tdcr_cosserat_opts opts;

  /* --- state */
  double* z;                   /* shooting unknowns: base wrench in the base frame (force N,
                                  moment N*m), then 3 multipliers per portion (N*m) */
  int n_engaged;               /* engaged mechanisms */
  int engaged[TDCR_MAX_LOCKS]; /* engaged disks, ascending */
  int n_portion;
  tdcr_portion* portion;            /* (TDCR_MAX_LOCKS); target: bending-angle vector (rad)
                                       and twist (rad) held; moment: the multipliers */
  double tension[TDCR_MAX_TENDONS]; /* tensions of the last equilibrium incl. pretension, N */
  int fric_dir[TDCR_MAX_TENDONS];   /* +1 loading, -1 unloading (discrete tendons) */
  double gravity[3];                /* m/s^2, base frame */
  int n_load;
  tdcr_load load[2 * TDCR_MAX_STEP_LOADS];
  int has_equilibrium;

  /* --- results of the last solve */
  int converged;
  int iterations; /* Newton iterations, all attempts */
  int n_eval;     /* shooting evaluations (each with its Jacobian) */
  double residual;
  double constraint_residual; /* worst locked-length violation, m */
  double* pos;                /* disk centres, m (3(n+1)), base frame */
  double* rot;                /* disk frames, rows (9(n+1)), base frame */
  char errmsg[512];

  void* work; /* opaque */
} tdcr_cosserat_data;

/* Make data for a finalized robot with options o (NULL: defaults). Starts
 * straight, unloaded and unlocked. Caller owns it. NULL on no memory or bad
 * options. */
tdcr_cosserat_data* tdcr_cosserat_data_create(const tdcr_robot* r, const tdcr_cosserat_opts* o);
/* Nullable: d. */
void tdcr_cosserat_data_destroy(tdcr_cosserat_data* d);
/* Back to straight, unloaded, unlocked. */
void tdcr_cosserat_data_reset(const tdcr_robot* r, tdcr_cosserat_data* d);

/* One step of a sequence, as tdcr_solve_step: engage new locks at the
 * current equilibrium (recording each new portion's held values), release
 * others, set friction directions, solve warm-started from the previous
 * equilibrium, and continue by load halving if that fails. Returns TDCR_OK,
 * TDCR_ENOCONV (data restored to the previous equilibrium, converged = 0,
 * residual set), TDCR_EINVAL (bad step) or TDCR_ENUMERIC. */
tdcr_status tdcr_cosserat_solve_step(const tdcr_robot* r, tdcr_cosserat_data* d,
                                     const tdcr_step* s);

/* Every step of s in order from d's current state (reset it first for a
 * fresh start); stops at the first failure and returns its status, with
 * *failed_step (nullable) its index (-1 when all converged). */
tdcr_status tdcr_cosserat_solve_sequence(const tdcr_robot* r, tdcr_cosserat_data* d,
                                         const tdcr_sequence* s, int* failed_step);

/* Number of shooting unknowns of the current lock set: 6 + 3 n_portion. */
int tdcr_cosserat_n_unknown(const tdcr_robot* r, const tdcr_cosserat_data* d);

/* The shooting residual f (size tdcr_cosserat_n_unknown) at unknowns z for
 * d's current scene, and its forward-sensitivity Jacobian J (row-major,
 * nullable). Also leaves the disk frames of z in d->pos, d->rot. Returns
 * TDCR_OK or TDCR_ENUMERIC (non-finite state, or a disk's tendon balance
 * found no solution). */
tdcr_status tdcr_cosserat_shoot(const tdcr_robot* r, tdcr_cosserat_data* d, const double* z,
                                double* f, double* J);

/* Tip compliance matrix C (36, row-major, SI) at d's converged equilibrium,
 * in the form of the PCC model's tdcr_compliance (tdcr_stiffness.h): a small
 * extra wrench on the tip disk (fx, fy, fz at its centre, mx, my, mz; base
 * frame, N, N*m) -> the tip centre's displacement (m) and rotation vector
 * (rad), base frame, with tensions at the base, friction directions, engaged
 * locks and the portions' held values fixed. By the implicit function
 * theorem on the shooting: C = -P J^-1 B with the exact shooting Jacobian J
 * (one LU, six solves). dC (nullable): its numerical floor, the change of C
 * when J and B are perturbed by N eps relative in a fixed +-1 pattern, as
 * tdcr_compliance_floor (one more shooting pass); for tdcr_cmi_set_floor.
 * d's disk frames are recomputed at the same unknowns; its solve results
 * are not changed. Returns TDCR_OK, TDCR_EINVAL (no converged equilibrium,
 * or data of another robot) or TDCR_ENUMERIC (singular J, non-finite C;
 * message in d->errmsg). */
tdcr_status tdcr_cosserat_compliance(const tdcr_robot* r, tdcr_cosserat_data* d, double C[36],
                                     double dC[36]);

/* Copy the last result into a PCC data made from the same robot: disk
 * frames, tensions, converged flag, residual, iterations, evaluations (its
 * configuration q is not touched). For printing and comparison. */
void tdcr_cosserat_export(const tdcr_cosserat_data* c, tdcr_data* d);

#ifdef __cplusplus
}
#endif

#endif
