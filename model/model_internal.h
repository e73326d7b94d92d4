/* model_internal.h: helpers shared by the files of model/ (never included
 * from another module).
 *
 * File order of the model module (a file uses only those before it; the
 * YAML files are yaml_internal.h's):
 *   math3.c, lu.c, library.c   numeric kernel (tdcr_math.h), clock, messages
 *   kinematics.c, arc_point.c  eqs. (1)-(7): frames, backbone lengths
 *   tendon_length.c            the displacement rows of a displacement-driven solve
 *   statics.c                  the residual of section IV
 *   jacobian.c                 its analytic (and finite-difference) Jacobian
 *   newton.c                   Newton, reduced models, the cached LU
 *   linearize.c                J, B, P for compliance and planning
 *   data.c                     tdcr_data, snapshots, friction sync
 *   tendon_report.c            each tendon's displacement at an equilibrium
 *   solve.c                    one step of a sequence: locks, continuation
 * data.c sizes the Jacobian's buffers (model_jac_buf_size) and the
 * snapshots' factorisation, which newton.c fills: the one use of a later
 * file, at allocation only. */
#ifndef TDCR_MODEL_INTERNAL_H
#define TDCR_MODEL_INTERNAL_H

#include <stdarg.h>

#include "tdcr_model.h"

/* ---------------------------------------------------------- small math */

/* Small 3-vector and 3x3 (row-major) helpers, output first; inline because
 * the residual and Jacobian call them O(n^2) times. */
static inline void model_cross(double res[3], const double a[3], const double b[3]) {
  double x = a[1] * b[2] - a[2] * b[1];
  double y = a[2] * b[0] - a[0] * b[2];
  double z = a[0] * b[1] - a[1] * b[0];
  res[0] = x;
  res[1] = y;
  res[2] = z;
}

/* res = R v */
static inline void model_mat_vec(double res[3], const double R[9], const double v[3]) {
  double x = R[0] * v[0] + R[1] * v[1] + R[2] * v[2];
  double y = R[3] * v[0] + R[4] * v[1] + R[5] * v[2];
  double z = R[6] * v[0] + R[7] * v[1] + R[8] * v[2];
  res[0] = x;
  res[1] = y;
  res[2] = z;
}

/* res = R^T v */
static inline void model_mat_tvec(double res[3], const double R[9], const double v[3]) {
  double x = R[0] * v[0] + R[3] * v[1] + R[6] * v[2];
  double y = R[1] * v[0] + R[4] * v[1] + R[7] * v[2];
  double z = R[2] * v[0] + R[5] * v[1] + R[8] * v[2];
  res[0] = x;
  res[1] = y;
  res[2] = z;
}

/* res = A B (3x3); res may not alias A or B */
static inline void model_mat_mul(double res[9], const double A[9], const double B[9]) {
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      res[3 * i + j] = A[3 * i] * B[j] + A[3 * i + 1] * B[3 + j] + A[3 * i + 2] * B[6 + j];
}

/* Normal of disk i from its frame R (row-major): the frame's z column. */
static inline void model_disk_normal(double n[3], const double R[9]) {
  n[0] = R[2];
  n[1] = R[5];
  n[2] = R[8];
}

/* Rotation of a subsegment from the frames of its base (Rp) and distal (Rd)
 * disks: Rs = Rp^T Rd. */
static inline void model_subsegment_rotation(double Rs[9], const double Rp[9], const double Rd[9]) {
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      Rs[3 * i + j] = Rp[i] * Rd[j] + Rp[3 + i] * Rd[3 + j] + Rp[6 + i] * Rd[6 + j];
}

/* ---------------------------------------------------------- kinematics */

/* Transform of one subsegment of length l with configuration
 * k = (kappa_x, kappa_y, epsilon): rotation R (eq. 4) and end point p
 * (eq. 3), both in the frame of the subsegment's base disk. Smooth and
 * finite as kappa -> 0 (series). */
void model_subsegment(double R[9], double p[3], const double k[3], double l);

/* Disk frames from the configuration q (3n): pos (3(n+1)), rot (9(n+1)). */
void model_forward(const tdcr_robot* r, const double* q, double* pos, double* rot);

/* Length of passive backbone at angle psi and pitch radius rb through one
 * subsegment of configuration k and length l, by the method in d->opts
 * (call model_refresh_quadrature first). */
double model_backbone_length(const tdcr_data* d, const double k[3], double l, double rb,
                             double psi);

/* Backbone lengths between disks p < q (n_backbone values). */
void model_portion_lengths(const tdcr_robot* r, tdcr_data* d, const double* q, int p, int qd,
                           double* len);

/* Cache the Gauss-Legendre rule on [0, 1] of d->opts in the work. */
void model_refresh_quadrature(tdcr_data* d);

/* The constrained quantities of a locked portion: c[0], c[1] the bending
 * angle vector recovered from the backbone lengths (rad), c[2] the total
 * twist sum(eps_j l_j) (rad). See statics.c for why. */
void model_portion_measure(const tdcr_robot* r, const double* len, const double* q, int p, int qd,
                           double c[3]);
/* The same with the backbones' cos and sin given (the work's cb, sb: the
 * residual calls it at every evaluation, and six libm calls were 5 % of
 * it). */
void model_portion_measure_cs(const tdcr_robot* r, const double* cbs, const double* sbs,
                              const double* len, const double* q, int p, int qd, double c[3]);

/* The elastic lock (lock_elastic.c): bending stiffness Kb (2x2 row-major,
 * N*m/rad on the bending-angle vector) and twist stiffness kt (N*m/rad) of a
 * portion of length lp, and the portion's three rows (N*m) at measures c,
 * held values target and internal moment M. */
void model_lock_stiffness(const tdcr_robot* r, double lp, double Kb[4], double* kt);
void model_portion_rows_elastic(const tdcr_robot* r, double lp, const double c[3],
                                const double target[3], const double M[3], double f[3]);

/* ---------------------------------------------------------- statics */

struct model_work;

/* Residual at unknowns x for the scene in d (engaged portions, tensions,
 * friction directions, gravity, loads). Returns 0 or a GSL status
 * (GSL_EBADFUNC on NaN/Inf or an unphysical configuration). */
int model_residual(const tdcr_robot* r, tdcr_data* d, const double* x, double* f);

/* Forward-difference Jacobian of the residual (N x N, row-major). */
int model_jacobian_fd(const tdcr_robot* r, tdcr_data* d, const double* x, double* J);

/* Analytic Jacobian of the residual (N x N, row-major), jacobian.c. */
int model_jacobian_analytic(const tdcr_robot* r, tdcr_data* d, const double* x, double* J);

/* Same, when the last model_residual call was at x with the current scene
 * (its frames, pieces and loads are reused). */
int model_jacobian_fresh(const tdcr_robot* r, tdcr_data* d, const double* x, double* J);

/* Same, only the columns J S of the planar model about the plane at angle
 * alpha (newton.c's basis), by linearity: the combination cos(alpha) d/dkx
 * + sin(alpha) d/dky of subsegment c in column 3(c-1), -sin d/dMx + cos
 * d/dMy of portion p in column 3n+3p; other columns are stale. */
int model_jacobian_planar(const tdcr_robot* r, tdcr_data* d, const double* x, double alpha,
                          double* J);

/* Jacobian by the method in d->opts. */
int model_jacobian(const tdcr_robot* r, tdcr_data* d, const double* x, double* J);

/* Size of jac_buf for a robot, doubles. */
size_t model_jac_buf_size(const tdcr_robot* r);

/* Elastic moment (eqs. 10-12) and its 3x3 derivative dm/dk (row-major,
 * nullable). Returns -1 when a backbone's bend radius reaches its pitch
 * radius (unphysical), else 0. */
int model_elastic_moment(const tdcr_robot* r, const struct model_work* wk, const double k[3],
                         double m[3], double* dm);

/* Derivatives of the subsegment transform w.r.t. k = (kx, ky, eps): for
 * each component a, the spatial rotation increment dpsi[3a..] (frame of the
 * base disk: dR R^T = [dpsi]x) and dp[3a..]. */
void model_subsegment_diff(double dpsi[9], double dp[9], const double k[3], double l);

/* d(length)/dk of one backbone through one subsegment (quadrature rule). */
void model_backbone_length_diff(const tdcr_data* d, const double k[3], double l, double rb,
                                double psi, double g[3]);

/* Scalar s of the partially constrained tendon force at a disk the tendon
 * passes through (statics.c): the force is T_out u_out - T_in u_in - s n,
 * s = T_in (1 - u_in . n) - T_out (1 - u_out . n), n the disk normal. */
static inline double model_pass_normal(double T_in, const double u_in[3], double T_out,
                                       const double u_out[3], const double nrm[3]) {
  double a = 0.0, b = 0.0;
  for (int c = 0; c < 3; c++) {
    double di = u_in[c] - nrm[c], d_o = u_out[c] - nrm[c];
    a += di * di;
    b += d_o * d_o;
  }
  return 0.5 * (T_in * a - T_out * b); /* 1 - u.n = |u - n|^2 / 2 for unit u, n */
}

/* d ln(tension) of tendon k's piece c (*dlnTc) and of its pieces beyond
 * disk c (*dlnTp) for the rigid motion (w, spatial rotation) of subsegment c
 * with piece c turned by du (jacobian.c; needs the wrap gradients that
 * model_jacobian_fresh computes). */
void model_tension_change(const tdcr_robot* r, const struct model_work* wk, int c, int k,
                          const double w[3], const double du[3], double* dlnTc, double* dlnTp);

/* ---------------------------------------------------- tendon lengths */

/* Row scale of a displacement row, N*m per m of length mismatch:
 * EI_ref / (l r_d), the bending stiffness of the robot seen through one
 * tendon's lever arm. */
double model_tendon_row_scale(const tdcr_robot* r);

/* In displacement mode, the tensions of x (taut tendons; slack ones 0) into
 * d->tension; no-op otherwise. */
void model_tendon_set_tensions(const tdcr_robot* r, tdcr_data* d, const double* x);

/* The displacement rows (one per taut tendon, after the 3n + 3d rows), from
 * the pieces and capstan factors model_residual just stored. */
void model_tendon_rows(const tdcr_robot* r, const tdcr_data* d, double* f);

/* Tendon k's path length L (m) and sum_i c_i l_i (m, its capstan-weighted
 * length: the stretch is T sum / EA) at the frames pos, rot, friction
 * factors of the work. */
void model_tendon_path(const tdcr_robot* r, const tdcr_data* d, const double* pos,
                       const double* rot, int k, double* L, double* cl);

/* d->displacement of d's equilibrium (frames d->pos, d->rot current). */
void model_tendon_report(const tdcr_robot* r, tdcr_data* d);

/* Wrap angle between unit directions u1, u2 (smoothed at 0, see
 * statics.c) and its gradients w.r.t. u1 and u2 (nullable). */
double model_wrap_angle(const double u1[3], const double u2[3], double g1[3], double g2[3]);

/* Newton's method with the analytic Jacobian and LU on the model kind's
 * reduced system (newton.c); x in/out; f0 (nullable) the full residual at x
 * when the caller has it and the frames of wk are those of x (the full
 * model then skips its first evaluation); returns 1 when the full residual
 * meets the tolerance. */
int model_newton(const tdcr_robot* r, tdcr_data* d, tdcr_model_kind kind, double alpha, double* x,
                 const double* f0, double* res);

/* 1 and the plane angle if the scene is symmetric about a plane through z. */
int model_planar_scene(const tdcr_robot* r, const tdcr_data* d, double* alpha);

/* ---------------------------------------------------------- data */

typedef struct model_work model_work;

#define MODEL_BROYDEN_MAX 24 /* rank-one updates kept on one factorisation */

/* scratch buffers, sized in tdcr_data_create */
struct model_work {
  int n_max;       /* largest unknown count: 3n + 3*(n_lock-1) */
  double* x;       /* unknowns (n_max) */
  double* f;       /* residual (n_max) */
  double* f2;      /* residual (n_max) */
  double* xh;      /* perturbed unknowns (n_max) */
  double* J;       /* Jacobian (n_max^2) */
  double* pos;     /* disk centres for residual evaluation (3(n+1)) */
  double* rot;     /* disk frames for residual evaluation (9(n+1)) */
  double* res_q;   /* the configuration pos and rot belong to (3n): a converged step
                      takes its frames from them instead of recomputing */
  double* hole;    /* tendon hole positions, (n+1) x n_tendon x 3 */
  double* fcum;    /* cumulative force from the tip (3(n+2)) */
  double* mcum;    /* cumulative moment about the origin (3(n+2)) */
  double* len;     /* backbone lengths scratch (n_backbone) */
  int* portion_of; /* portion index of each subsegment 1..n, -1 if free (n+1) */
  /* stored by model_residual for the analytic Jacobian; piece i of tendon k
     runs from the hole on disk i-1 to the hole on disk i (index i*nt + k) */
  double* piece_u;   /* unit direction, (n+1) x n_tendon x 3 */
  double* piece_len; /* length, m ((n+1) x n_tendon) */
  double* piece_T;   /* tension, N ((n+1) x n_tendon) */
  double* piece_c;   /* capstan factor: tension per unit base tension ((n+1) x n_tendon) */
  double* fw;        /* world-fixed force at each disk centre, N (3(n+2)) */
  double* mp;        /* pure external moment at each disk, N*m (3(n+2)) */
  double* jac_buf;   /* cumulative sums for the Jacobian (see jacobian.c) */
  void** solver;     /* gsl_multiroot_fdfsolver*, one per portion count (n_lock) */
  int n_solver;
  tdcr_state* saved; /* state before a step, for restore on failure */
  long n_eval;       /* residual evaluations counter */
  double ct[TDCR_MAX_TENDONS], st[TDCR_MAX_TENDONS];     /* cos, sin of tendon angles */
  double cb[TDCR_MAX_BACKBONES], sb[TDCR_MAX_BACKBONES]; /* cos, sin of backbone angles */
  double* wrap_g; /* d(wrap angle at disk i)/d(u_in), d/d(u_out): (n+1) x n_tendon x 6 */
  /* newton.c: bases and buffers of the (reduced) Newton solve */
  double* Jr;                        /* reduced Jacobian and its LU, n_max^2 */
  double *y, *yt, *g, *gt, *dy, *fa; /* n_max each */
  double *xn, *xt, *xc, *xb;         /* n_max each (xc: scene solve, xb: continuation) */
  int* perm;                         /* LU permutation (n_max) */
  int *s_idx, *w_idx;                /* sparse S and W: 2 entries per column/row (2 n_max) */
  double *s_val, *w_val;
  double *gprev, *yprev; /* residual and unknowns before a step (n_max) */
  double *bro_u, *bro_s; /* Broyden updates of the inverse (MODEL_BROYDEN_MAX x n_max) */
  int n_broyden;
  int lu_valid, lu_sig; /* Jr holds the LU of this system */
  int lu_M;             /* its size */
  long n_jac, n_lu;     /* Jacobians and factorisations counter (as n_eval) */
  double lu_alpha;      /* plane of a planar system's LU */
  /* signed friction factor per tendon used by the residual: the friction
     direction, except during continuation, which blends it (solve.c) */
  double fric_signed[TDCR_MAX_TENDONS];
  int gl_n; /* cached Gauss-Legendre rule on [0, 1] */
  double gl_x[20], gl_w[20];
  /* displacement-driven solve (tendon_length.c, solve.c): while disp_mode
     is set the unknowns are x = [q; M_int; tensions of the n_active taut
     tendons active[]] and the residual gains one length row per taut
     tendon; the slack ones have tension 0 */
  int disp_mode;
  int n_active;
  int active[TDCR_MAX_TENDONS];
  double disp_target[TDCR_MAX_TENDONS]; /* displacements of the scene, m */
  /* Newton's stopping residual as a fraction of opts.tol_residual (1; a
     solve from a guess, tdcr_solve_step_from, sets GUESS_TOL_SCALE while
     it runs, see solve.c) */
  double tol_scale;
};

/* Unknowns of d's current system (tdcr_n_unknown, for the files before
 * data.c): 3n + 3 n_portion, plus the taut tendons' tensions while a
 * displacement-driven solve runs. */
static inline int model_n_unknown(const tdcr_robot* r, const tdcr_data* d) {
  const model_work* wk = d->work;
  return 3 * r->n_disk + 3 * d->n_portion + (wk->disp_mode ? wk->n_active : 0);
}

/* Set d->errmsg and return s. */
tdcr_status model_fail(tdcr_data* d, tdcr_status s, const char* fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Recompute portion_of from d's portions. */
void model_update_portion_map(const tdcr_robot* r, tdcr_data* d);

/* Newton's starting point from snapshot g (solve.c's tdcr_solve_step_from):
 * when g's engaged locks and portions are d's (just updated for the step),
 * x gets g's configuration and portion moments, the work g's factorisation,
 * and 1 is returned; else 0 and nothing changes. */
int model_state_guess(const tdcr_data* d, const tdcr_state* g, double* x);

/* Make the residual use d's friction directions as they are. */
void model_sync_friction(const tdcr_robot* r, tdcr_data* d);

#endif
