/* cosserat_internal.h: helpers shared by the files of model/cosserat/.
 *
 * File order (a file uses only those before it):
 *   cosserat_rod.c    the rod between two disks: constitutive law, ODE and
 *                     its variational equations, RK4 map with its Jacobian
 *   cosserat_disk.c   the load of the tendons on a disk and its derivatives
 *   cosserat_shoot.c  the shooting residual and its Jacobian
 *   cosserat_newton.c Newton's method with a line search on the shooting
 *   cosserat_data.c   data lifecycle, options
 *   cosserat_solve.c  one step of a sequence: locks, friction, continuation
 *   cosserat_compliance.c  the tip compliance of an equilibrium (implicit
 *                     function theorem on the shooting)
 */
#ifndef TDCR_COSSERAT_INTERNAL_H
#define TDCR_COSSERAT_INTERNAL_H

#include "tdcr_cosserat.h"

#define COS_MAX_CABLE (TDCR_MAX_TENDONS + TDCR_MAX_BACKBONES)
#define COS_MAX_Z (6 + 3 * (TDCR_MAX_LOCKS - 1))
#define COS_NY 18   /* integrated state: p (3), R (9), m (3), c (3) */
#define COS_NIN 9   /* map inputs: start force (3), moment (3), multipliers (3) */
#define COS_NOUT 21 /* map outputs: p (3), R (9), n (3), m (3), c (3) */

/* What acts inside one subsegment: the "cables" (tendons in continuous
 * mode, passive backbones of a locked portion), at offset r in the rod's
 * frame with tension tau (N) = tau0 + dtau . lambda. */
typedef struct cos_cable {
  double r[3];
  double tau;
  double dtau[3];
} cos_cable;

typedef struct cos_seg {
  double l;   /* length, m */
  int n_step; /* RK4 steps */
  int ext;    /* shear and extension on */
  int locked; /* in a locked portion: twist multiplier and c integrals */
  int n_cable;
  cos_cable cable[COS_MAX_CABLE];
  double EI_c, EI_b, GJ; /* N*m^2 (EI_b 0 without passive backbones) */
  double Kse[3];         /* GA, GA, EA, N */
  int n_bb;              /* passive backbones (eq. 12 and the c densities) */
  double rb;             /* their pitch radius, m */
  double cb[TDCR_MAX_BACKBONES], sb[TDCR_MAX_BACKBONES];
  double a[TDCR_MAX_BACKBONES][2]; /* c density weights: c_i = sum_b a_bi |q_b| */
} cos_seg;

/* The map of one subsegment from its base frame: outputs o (COS_NOUT) for
 * inputs (start wrench in the base frame of the subsegment, multipliers);
 * J = do/din (COS_NOUT x COS_NIN, row-major). */
typedef struct cos_map {
  double o[COS_NOUT];
  double J[COS_NOUT * COS_NIN];
} cos_map;

/* Integrate subsegment sg from the identity frame with start wrench w (force,
 * moment; base frame of the subsegment) and multipliers lam. ncol: 6 (no
 * multipliers) or 9. Returns 0, or -1 on a non-finite state or a failed
 * constitutive solve. */
int cos_seg_map(const cos_seg* sg, const double w[6], const double lam[3], int ncol, cos_map* m);

/* ---------------------------------------------------------- disk loads */

/* Partially constrained tendon at a disk (PCC model's form): incoming piece
 * a = h - h_prev, outgoing b = h_next - h (pass == 0: the tendon ends here).
 * f: force on the disk; T_out: tension beyond. Derivatives (nullable as a
 * set, dF 3 x 10: w.r.t. a (3), b (3), normal (3), T_in; dT 1 x 10). */
void cos_tendon_force(const double a[3], const double b[3], const double nrm[3], double T_in,
                      double mu, int pass, double f[3], double* T_out, double* dF, double* dT);

/* ---------------------------------------------------------- work */

typedef struct cos_work {
  int n; /* disks */
  int nz_max;
  double* zt;              /* trial unknowns (COS_MAX_Z) */
  double *f, *ft, *J, *dz; /* Newton buffers */
  int* piv;
  double* zsave;
  cos_map* map;    /* (n + 1): map of subsegment j at index j */
  int* ready;      /* map[j] already computed in this evaluation (n + 2) */
  int y_valid;     /* y holds a previous evaluation's start wrenches (warm start) */
  double* y;       /* start wrench of each subsegment (6 (n + 1)) */
  double* T;       /* tension of piece j of tendon k at [j nt + k] ((n + 2) nt) */
  double* dP;      /* derivatives w.r.t. z of disk centres (3 nz (n + 1)) */
  double* dR;      /* of disk frames (9 nz (n + 1)) */
  double* dT;      /* of tensions (nz (n + 2) nt) */
  double* dy;      /* of the current subsegment's start wrench (6 nz) */
  double* dy2;     /* of the next one (6 nz) */
  double* dmo;     /* of a map's outputs (COS_NOUT nz) */
  double* dc;      /* of constraint integrals (3 nz per portion) */
  double* c;       /* constraint integrals (3 per portion) */
  double* cseg;    /* held-value integrals of each subsegment (3 (n + 1)), last evaluation */
  int* portion_of; /* (n + 1) */
  double fric_signed[TDCR_MAX_TENDONS];
  /* saved state for a failed step */
  int s_n_engaged, s_engaged[TDCR_MAX_LOCKS], s_n_portion, s_has_eq;
  tdcr_portion* s_portion;
  double s_tension[TDCR_MAX_TENDONS];
  int s_fric[TDCR_MAX_TENDONS];
  double s_gravity[3];
  int s_n_load;
  tdcr_load s_load[2 * TDCR_MAX_STEP_LOADS];
  long n_eval;
} cos_work;

/* Subsegment j's description for the current scene of d. */
void cos_seg_setup(const tdcr_robot* r, const tdcr_cosserat_data* d, int j, cos_seg* sg);

/* The shooting residual (and Jacobian, nullable) at z; 0 or -1. */
int cos_shoot(const tdcr_robot* r, tdcr_cosserat_data* d, const double* z, double* f, double* J);

/* Newton on the shooting from z (in/out); returns 1 when converged, *res the
 * final residual inf-norm. */
int cos_newton(const tdcr_robot* r, tdcr_cosserat_data* d, double* z, double* res);

/* Set d->errmsg, return s. */
tdcr_status cos_fail(tdcr_cosserat_data* d, tdcr_status s, const char* fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Portion map from d's portions. */
void cos_update_portion_map(const tdcr_robot* r, tdcr_cosserat_data* d);

/* The constraint scale of a portion's rows (N*m per rad): bending, twist. */
void cos_portion_scale(const tdcr_robot* r, const tdcr_portion* po, double* sb, double* st);

#endif
