/* tdcr_math.h: the one numeric kernel of lockplan, and the small helpers
 * every module shares (part of the model library, lockplan::model).
 *
 * Dense LU with partial pivoting (the model's Newton steps, the compliance
 * C = -P J^-1 B and the planner's sensitivities all factor the same kind of
 * sparse-ish square Jacobian), the rotation log map, norms, and the seeded
 * random numbers every search and fit draws from. All of them allocate
 * nothing and keep no hidden state, so they may be called from any thread.
 * Matrices are row-major (A[i*n + j]), as everywhere in lockplan. The clock
 * is in tdcr_clock.h, the message formatter (tdcr_errf) in tdcr_model.h.
 */
#ifndef TDCR_MATH_H
#define TDCR_MATH_H

#include <stddef.h>
#include <stdint.h>

#include "tdcr_model.h"

#ifdef __cplusplus
extern "C" {
#endif

/* ------------------------------------------------------------ dense LU */

/* In-place LU factorisation with partial pivoting of the n x n matrix A:
 * P A = L U, L unit lower (stored below the diagonal), U upper; at step k
 * row k was swapped with row piv[k] >= k (whole rows, multipliers
 * included). piv has room for n ints. Returns 0, or -1 when a pivot column
 * is all zero or not finite (A is then partly overwritten). No allocation:
 * gsl_linalg_LU_decomp allocates a workspace on every call in GSL 2.7. */
int tdcr_lu_factor(double* A, int n, int* piv);

/* Solve A x = b with the factors of tdcr_lu_factor; b (n values) is
 * overwritten with x. */
void tdcr_lu_solve(const double* LU, int n, const int* piv, double* b);

/* ------------------------------------------------------------ rotations, norms */

/* Rotation vector w (rad, |w| in [0, pi]) of the rotation matrix R
 * (row-major): R = exp([w]x). Accurate to round-off over the whole range:
 * a series near 0, the skew part of R while cos|w| > -0.9, and the
 * symmetric part R + R^T near pi, where the skew part vanishes (its sign
 * still picks w or -w; at exactly pi both are logs and either may be
 * returned). */
void tdcr_rot_log(double w[3], const double R[9]);

/* The rotation of measured data into the base frame (tdcr_robot.
 * base_rotation, CONVENTIONS.md, Measurements): R = Rz(g) Ry(b) Rx(a) for
 * rot = (a, b, g) in rad, row-major; the data are rotated about x first. */
void tdcr_base_rotation_matrix(const double rot[3], double R[9]);

/* Euclidean norm of a 3-vector. */
double tdcr_norm3(const double v[3]);

/* Largest absolute value of v (n values, 0 for n <= 0); +inf when a value
 * is not finite (NaN included), so that a test `norm < tol` fails. */
double tdcr_norm_inf(const double* v, int n);

/* ------------------------------------------------------------ random numbers, sorting */

#define TDCR_PI 3.14159265358979323846

/* splitmix64: the only random numbers of lockplan, seeded explicitly (a
 * plan's, a study's or a fit's seed option), so results never depend on
 * rand() or on another library's generator. */
typedef struct tdcr_rng {
  uint64_t s;
} tdcr_rng;
void tdcr_rng_seed(tdcr_rng* g, unsigned long seed);
double tdcr_rng_uniform(tdcr_rng* g); /* [0, 1) */

/* Sort n ints ascending in place (insertion sort: the lists are lock sets
 * and index lists of a few dozen at most). */
void tdcr_sort_ints(int* v, int n);

#ifdef __cplusplus
}
#endif

#endif /* TDCR_MATH_H */
