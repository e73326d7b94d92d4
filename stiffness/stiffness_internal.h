/* stiffness_internal.h: helpers shared by the files of stiffness/ (never
 * included from another module). */
#ifndef TDCR_STIFFNESS_INTERNAL_H
#define TDCR_STIFFNESS_INTERNAL_H

#include <stddef.h>

#include "tdcr_stiffness.h"

/* Scratch of the compliance computations, sized from the robot at creation
 * (largest unknown count N_max = 3n + 3 (n_lock - 1)). */
struct tdcr_compliance_work {
  const tdcr_robot* robot; /* robot it was made for (not owned) */
  int n_max;               /* largest unknown count */
  double* J;               /* residual Jacobian, then its LU factors (N_max^2) */
  double* B;               /* d(residual)/d(tip wrench) (N_max x 6) */
  double* P;               /* d(tip pose)/d(unknowns) (6 x N_max) */
  double* x;               /* one solve J x = b (N_max) */
  size_t* perm;            /* LU permutation (N_max) */
  tdcr_state* state;       /* snapshot for the finite-difference path */
  double* pos;             /* disk centres of a reference shape (3(n+1)) */
};

/* Map a GSL status to a tdcr_status (the one place this is done). */
tdcr_status stiffness_gsl_status(int gsl_status);

/* Write a printf-style message to d->errmsg and return s. */
tdcr_status stiffness_fail(tdcr_data* d, tdcr_status s, const char* fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 3, 4)))
#endif
    ;

/* Write a printf-style message to err (nullable, err_sz may be 0) and
 * return s. */
tdcr_status stiffness_errf(char* err, size_t err_sz, tdcr_status s, const char* fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 4, 5)))
#endif
    ;

/* Rotation vector of a rotation matrix (row-major), rad: the log map,
 * accurate for small angles (series) and up to pi. */
void stiffness_rot_log(double w[3], const double R[9]);

/* Monotonic wall clock, s. */
double stiffness_now(void);

#endif
