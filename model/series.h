/* series.h: truncated Taylor series for the small arguments the residual
 * meets at every disk (internal to model/).
 *
 * A subsegment bends by t = kappa l <= 0.5 rad and twists by eps l far less;
 * a tendon's capstan exponent mu beta is a few hundredths. libm's sin, cos
 * and exp are correct for any argument and cost 15-50 ns each; on these
 * arguments a short polynomial is as accurate (truncation below 5e-17
 * relative, see each bound) at a few ns, and has no branch a vectoriser or
 * the out-of-order core must wait for. Outside its range each function
 * falls back to libm, so results never depend on the range, only the cost.
 * Polynomials are evaluated by Estrin's scheme (pairs, then pairs of pairs)
 * rather than Horner's: the chain of dependent multiplies is about half as
 * long.
 */
#ifndef TDCR_SERIES_H
#define TDCR_SERIES_H

#include <math.h>

/* c0 + c1 z + ... + c7 z^7 by Estrin's scheme */
static inline double series_poly8(const double c[8], double z) {
  double z2 = z * z, z4 = z2 * z2;
  double p01 = c[0] + c[1] * z, p23 = c[2] + c[3] * z;
  double p45 = c[4] + c[5] * z, p67 = c[6] + c[7] * z;
  return (p01 + z2 * p23) + z4 * (p45 + z2 * p67);
}

/* |x| below which series_sincos is used: the first omitted terms are
   x^17/17! relative to sin (1.4e-20) and x^16/16! (7.3e-19) */
#define SERIES_SINCOS_MAX 0.5

/* sin(x), cos(x) */
static inline void series_sincos(double x, double* s, double* c) {
  static const double cs[8] = {
      1.0,          -1.0 / 6,        1.0 / 120,          -1.0 / 5040,
      1.0 / 362880, -1.0 / 39916800, 1.0 / 6227020800.0, -1.0 / 1307674368000.0};
  static const double cc[8] = {1.0,         -1.0 / 2,       1.0 / 24,        -1.0 / 720,
                               1.0 / 40320, -1.0 / 3628800, 1.0 / 479001600, -1.0 / 87178291200.0};
  if (!(fabs(x) <= SERIES_SINCOS_MAX)) {
    *s = sin(x);
    *c = cos(x);
    return;
  }
  double z = x * x;
  *s = x * series_poly8(cs, z);
  *c = series_poly8(cc, z);
}

/* |x| below which series_exp is used: the first omitted term is
   x^16/16! = 7.3e-19 at 0.5, relative to exp(x) >= 0.6; below 1/16 (a
   capstan exponent mu beta at one disk, typically) ten terms suffice:
   x^10/10! = 2.5e-19 */
#define SERIES_EXP_MAX 0.5

/* exp(x): sum of x^k/k! to k = 9 or 15, as Estrin octets */
static inline double series_exp(double x) {
  static const double lo[8] = {1.0,      1.0,       1.0 / 2,   1.0 / 6,
                               1.0 / 24, 1.0 / 120, 1.0 / 720, 1.0 / 5040};
  static const double hi[8] = {1.0 / 40320,         1.0 / 362880,         1.0 / 3628800,
                               1.0 / 39916800,      1.0 / 479001600,      1.0 / 6227020800.0,
                               1.0 / 87178291200.0, 1.0 / 1307674368000.0};
  double ax = fabs(x);
  if (!(ax <= SERIES_EXP_MAX)) return exp(x);
  double x2 = x * x, x4 = x2 * x2, x8 = x4 * x4;
  if (ax <= 0.0625) return series_poly8(lo, x) + x8 * (hi[0] + hi[1] * x);
  return series_poly8(lo, x) + x8 * series_poly8(hi, x);
}

#endif
